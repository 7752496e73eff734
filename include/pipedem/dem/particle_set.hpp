#pragma once
/// \file
/// \brief Spheres in structure-of-arrays storage.
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <initializer_list>
#include <vector>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"

namespace pipedem::dem {

/// \brief Spheres in structure of arrays: one Eigen column per particle for vectors.
///
/// Any size distribution. Particles may be reordered (for memory locality); `id` is permanent
/// and keys contact histories across reorderings.
struct ParticleSet {
  Mat3X position_m;        ///< centre [m]
  Mat3X velocity_mps;      ///< [m/s]
  Mat3X spin_radps;        ///< angular velocity [rad/s]
  Mat3X force_n;           ///< total force of the last evaluation [N]
  Mat3X torque_nm;         ///< total torque of the last evaluation [N m]
  VecX radius_m;           ///< [m]
  VecX mass_kg;            ///< [kg]
  VecX inertia_kgm2;       ///< moment of inertia of a solid sphere, 2/5 m r^2 [kg m^2]
  std::vector<std::uint16_t> material;  ///< material index (user-defined meaning)
  std::vector<id_t> id;                 ///< permanent id

  std::size_t size() const { return static_cast<std::size_t>(radius_m.size()); }

  /// \brief Append a solid sphere. Throws input_error on a non-positive radius or density or a
  /// non-finite position or velocity.
  id_t add(const Vec3& position, double radius_m_, double density_kgm3, const Vec3& velocity = Vec3::Zero(),
           std::uint16_t material_index = 0) {
    check::positive("particle.radius_m", radius_m_);  // before the mass is formed from it
    check::positive("particle.density_kgm3", density_kgm3);
    const double m = density_kgm3 * 4.0 / 3.0 * pi * radius_m_ * radius_m_ * radius_m_;
    return add_with_mass(position, radius_m_, m, velocity, material_index);
  }

  /// \brief Append a sphere of given mass (inertia of a solid sphere). Throws input_error on a
  /// non-positive radius or mass or a non-finite position or velocity.
  id_t add_with_mass(const Vec3& position, double radius, double mass, const Vec3& velocity = Vec3::Zero(),
                     std::uint16_t material_index = 0) {
    check::positive("particle.radius_m", radius);
    check::positive("particle.mass_kg", mass);
    for (int k = 0; k < 3; ++k) check::finite("particle.position_m", position[k]);
    for (int k = 0; k < 3; ++k) check::finite("particle.velocity_mps", velocity[k]);
    const auto n = static_cast<Eigen::Index>(size());
    resize_rows(n + 1);
    return set_row(n, position, velocity, radius, mass, material_index);
  }

  /// \brief Append solid spheres of one density at once (one allocation, for packings of many
  /// particles). Validates as add() does.
  void add_many(const std::vector<Vec3>& positions, const std::vector<double>& radii_m, double density_kgm3,
                std::uint16_t material_index = 0) {
    check::positive("particle.density_kgm3", density_kgm3);
    std::vector<double> m(radii_m.size());
    for (std::size_t k = 0; k < m.size(); ++k) {
      check::positive("particle.radius_m", radii_m[k]);
      m[k] = density_kgm3 * 4.0 / 3.0 * pi * radii_m[k] * radii_m[k] * radii_m[k];
    }
    add_many_with_mass(positions, radii_m, m, std::vector<std::uint16_t>(radii_m.size(), material_index));
  }
  /// \brief Append spheres of given radii, masses and materials at once (solid-sphere inertia).
  void add_many_with_mass(const std::vector<Vec3>& positions, const std::vector<double>& radii_m, const std::vector<double>& masses_kg,
                          const std::vector<std::uint16_t>& materials) {
    if (positions.size() != radii_m.size() || masses_kg.size() != radii_m.size() || materials.size() != radii_m.size())
      throw input_error("add_many (counts)", static_cast<double>(radii_m.size()), "one radius, mass and material per position");
    for (std::size_t k = 0; k < positions.size(); ++k) {
      check::positive("particle.radius_m", radii_m[k]);
      check::positive("particle.mass_kg", masses_kg[k]);
      for (int c = 0; c < 3; ++c) check::finite("particle.position_m", positions[k][c]);
    }
    const auto n0 = static_cast<Eigen::Index>(size());
    resize_rows(n0 + static_cast<Eigen::Index>(positions.size()));
    for (std::size_t k = 0; k < positions.size(); ++k)
      set_row(n0 + static_cast<Eigen::Index>(k), positions[k], Vec3::Zero(), radii_m[k], masses_kg[k], materials[k]);
  }

  /// \brief Remove the particles for which `remove(index)` is true, keeping the others' order and
  /// ids. Returns how many were removed.
  template <class Predicate>
  std::size_t erase_if(Predicate&& remove) {
    std::vector<index_t> keep;
    keep.reserve(size());
    for (std::size_t k = 0; k < size(); ++k)
      if (!remove(static_cast<index_t>(k))) keep.push_back(static_cast<index_t>(k));
    const std::size_t removed = size() - keep.size();
    if (removed) permute(keep);
    return removed;
  }

  /// \brief Multiply every radius by `factor` at constant density: mass by factor^3, moment of
  /// inertia by factor^5.
  void scale_radii(double factor) {
    check::positive("scale_radii.factor", factor);
    radius_m *= factor;
    mass_kg *= factor * factor * factor;
    inertia_kgm2 *= factor * factor * factor * factor * factor;
  }

  /// \brief Reserve storage for n particles (Eigen matrices are resized on add; this only
  /// avoids repeated reallocation of the std::vectors).
  void reserve(std::size_t n) {
    material.reserve(n);
    id.reserve(n);
  }

  /// \brief Reorder so that new index k holds old index order[k] (order may leave indices out:
  /// those particles are dropped).
  void permute(const std::vector<index_t>& order) {
    const auto n = static_cast<Eigen::Index>(order.size());
    auto p3 = [&](Mat3X& a) {
      Mat3X b(3, n);
      for (Eigen::Index k = 0; k < n; ++k) b.col(k) = a.col(order[k]);
      a.swap(b);
    };
    auto p1 = [&](VecX& a) {
      VecX b(n);
      for (Eigen::Index k = 0; k < n; ++k) b[k] = a[order[k]];
      a.swap(b);
    };
    p3(position_m);
    p3(velocity_mps);
    p3(spin_radps);
    p3(force_n);
    p3(torque_nm);
    p1(radius_m);
    p1(mass_kg);
    p1(inertia_kgm2);
    std::vector<std::uint16_t> mat(order.size());
    std::vector<id_t> ids(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      mat[k] = material[order[k]];
      ids[k] = id[order[k]];
    }
    material.swap(mat);
    id.swap(ids);
  }

  /// \brief Index of the particle with permanent id `pid` (linear search: for tests and set-up).
  index_t index_of(id_t pid) const {
    for (std::size_t k = 0; k < id.size(); ++k)
      if (id[k] == pid) return static_cast<index_t>(k);
    throw input_error("particle id", static_cast<double>(pid), "an id of an existing particle");
  }

  /// Each particle's index by its permanent id, for set-up and files (a soil's index_of() is the
  /// step's own, built at its rebuilds).
  std::unordered_map<id_t, index_t> indices_by_id() const {
    std::unordered_map<id_t, index_t> at;
    at.reserve(id.size());
    for (std::size_t k = 0; k < id.size(); ++k) at.emplace(id[k], static_cast<index_t>(k));
    return at;
  }

  double max_radius() const { return size() ? radius_m.maxCoeff() : 0.0; }
  double min_radius() const { return size() ? radius_m.minCoeff() : 0.0; }

  /// \brief Kinetic energy, translational plus rotational [J].
  double kinetic_energy_j() const {
    double e = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
      e += 0.5 * mass_kg[i] * velocity_mps.col(i).squaredNorm() + 0.5 * inertia_kgm2[i] * spin_radps.col(i).squaredNorm();
    return e;
  }

  /// The whole state, for checkpoints (pipedem/io/state_archive.hpp).
  template <class Archive>
  void state(Archive& ar) {
    ar(position_m, velocity_mps, spin_radps, force_n, torque_nm, radius_m, mass_kg, inertia_kgm2, material, id, next_id_);
  }

 private:
  /// Sizes every per-particle array for n particles (the new rows not yet set).
  void resize_rows(Eigen::Index n) {
    for (Mat3X* a : {&position_m, &velocity_mps, &spin_radps, &force_n, &torque_nm}) a->conservativeResize(3, n);
    for (VecX* a : {&radius_m, &mass_kg, &inertia_kgm2}) a->conservativeResize(n);
  }
  /// Sets row i, the last one or the next of the appended ones: no spin, force or torque, a solid
  /// sphere's inertia, the next id (returned).
  id_t set_row(Eigen::Index i, const Vec3& position, const Vec3& velocity, double radius, double mass, std::uint16_t material_index) {
    position_m.col(i) = position;
    velocity_mps.col(i) = velocity;
    spin_radps.col(i).setZero();
    force_n.col(i).setZero();
    torque_nm.col(i).setZero();
    radius_m[i] = radius;
    mass_kg[i] = mass;
    inertia_kgm2[i] = 0.4 * mass * radius * radius;
    material.push_back(material_index);
    id.push_back(next_id_++);
    return id.back();
  }
  id_t next_id_ = 0;
};

}  // namespace pipedem::dem
