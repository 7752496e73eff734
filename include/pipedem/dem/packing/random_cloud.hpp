#pragma once
/// \file
/// \brief A random cloud of non-overlapping spheres in a box (random sequential addition), the
/// first stage of deposition under gravity and of radius expansion.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"
#include "pipedem/dem/packing/size_distribution.hpp"
#include "pipedem/dem/particle_set.hpp"

namespace pipedem::dem {

/// \brief Keeps spheres out of a cylinder (a pipe's volume): a sphere that reaches within
/// `radius_m` of the segment from a_m to b_m (extended to infinity along it when `infinite`) is
/// excluded.
struct CylinderKeepOut {
  Vec3 a_m = Vec3::Zero(), b_m = Vec3::UnitX();
  double radius_m = 0.0;
  bool infinite = true;
  bool operator()(const Vec3& centre_m, double r_m) const {
    const Vec3 axis = b_m - a_m;
    double s = (centre_m - a_m).dot(axis) / axis.squaredNorm();
    if (!infinite) s = std::clamp(s, 0.0, 1.0);
    return (centre_m - (a_m + s * axis)).norm() < radius_m + r_m;
  }
};

/// What random_cloud() is asked for.
struct CloudSettings {
  Vec3 lo_m = Vec3::Zero(), hi_m = Vec3::Ones();  ///< the box the spheres lie inside
  double solid_fraction = 0.3;  ///< sphere volume over box volume to aim at (used when count is 0)
  std::size_t count = 0;        ///< number of spheres to place (0: from solid_fraction)
  double density_kgm3 = 2650.0;
  double gap_m = 0.0;           ///< least clearance between spheres and to the box faces [m]
  std::uint64_t seed = 1;
  int attempts_per_sphere = 500;
  std::uint16_t material = 0;
  void validate() const {
    for (int k = 0; k < 3; ++k) {
      check::finite("cloud.lo_m", lo_m[k]);
      if (!(hi_m[k] > lo_m[k])) throw input_error("cloud.hi_m", hi_m[k], "> lo_m in every axis");
    }
    check::in_range("cloud.solid_fraction", solid_fraction, 1e-9, 0.5, "(0, 0.5] (a random cloud jams above about 0.38)");
    check::non_negative("cloud.gap_m", gap_m);
    check::positive("cloud.density_kgm3", density_kgm3);
    check::positive("cloud.attempts_per_sphere", attempts_per_sphere);
  }
};

/// What random_cloud() placed.
struct CloudReport {
  std::size_t requested = 0, placed = 0;
  double solid_fraction = 0.0;  ///< placed sphere volume over box volume
};

/// \brief Add a cloud of spheres drawn from `sizes` to `particles`, none overlapping another
/// (the particles already there included) nor leaving the box, none where `keep_out(centre,
/// radius)` is true. Largest first, each tried at up to attempts_per_sphere random places; those
/// that find none are left out (see the report). Deterministic for a given seed.
template <class KeepOut = bool (*)(const Vec3&, double)>
CloudReport random_cloud(ParticleSet& particles, SizeDistribution sizes, const CloudSettings& s,
                         KeepOut keep_out = [](const Vec3&, double) { return false; }) {
  s.validate();
  std::mt19937_64 rng(s.seed);
  const Vec3 extent = s.hi_m - s.lo_m;
  const double box_volume = extent.prod();
  std::size_t n = s.count;
  if (n == 0) n = static_cast<std::size_t>(std::llround(s.solid_fraction * box_volume / (pi / 6.0 * sizes.mean_cube_m3())));
  std::vector<double> radii(n);
  for (auto& r : radii) r = 0.5 * sizes.draw(rng);
  std::sort(radii.begin(), radii.end(), std::greater<>());
  const double r_max = std::max(radii.empty() ? 0.0 : radii.front(), particles.max_radius());
  for (int k = 0; k < 3; ++k)
    if (!(extent[k] > 2.0 * (r_max + s.gap_m)))
      throw input_error("cloud.hi_m - lo_m", extent[k], "> the largest diameter plus two gaps");

  // a cell list of side >= the largest diameter plus the gap: neighbours lie in the 27 cells around
  const double cell = 2.0 * r_max + s.gap_m;
  std::array<std::int64_t, 3> dims{};
  for (int k = 0; k < 3; ++k) dims[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(extent[k] / cell));
  std::vector<std::int64_t> head(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]), -1), next;
  std::vector<Vec3> centres;
  std::vector<double> rs;
  auto cell_of = [&](const Vec3& x, int k) {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>((x[k] - s.lo_m[k]) / extent[k] * static_cast<double>(dims[k])), 0, dims[k] - 1);
  };
  auto insert = [&](const Vec3& x, double r) {
    const auto c = (cell_of(x, 2) * dims[1] + cell_of(x, 1)) * dims[0] + cell_of(x, 0);
    centres.push_back(x);
    rs.push_back(r);
    next.push_back(head[static_cast<std::size_t>(c)]);
    head[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(centres.size() - 1);
  };
  auto free_at = [&](const Vec3& x, double r) {
    const std::int64_t cx = cell_of(x, 0), cy = cell_of(x, 1), cz = cell_of(x, 2);
    for (std::int64_t z = std::max<std::int64_t>(0, cz - 1); z <= std::min(dims[2] - 1, cz + 1); ++z)
      for (std::int64_t y = std::max<std::int64_t>(0, cy - 1); y <= std::min(dims[1] - 1, cy + 1); ++y)
        for (std::int64_t xx = std::max<std::int64_t>(0, cx - 1); xx <= std::min(dims[0] - 1, cx + 1); ++xx)
          for (auto q = head[static_cast<std::size_t>((z * dims[1] + y) * dims[0] + xx)]; q >= 0; q = next[static_cast<std::size_t>(q)]) {
            const double d = r + rs[static_cast<std::size_t>(q)] + s.gap_m;
            if ((centres[static_cast<std::size_t>(q)] - x).squaredNorm() < d * d) return false;
          }
    return true;
  };
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3 x = particles.position_m.col(static_cast<Eigen::Index>(i));
    if ((x.array() > s.lo_m.array() - r_max).all() && (x.array() < s.hi_m.array() + r_max).all()) insert(x, particles.radius_m[static_cast<Eigen::Index>(i)]);
  }
  std::vector<Vec3> placed;
  std::vector<double> placed_r;
  double volume = 0.0;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double r : radii) {
    const Vec3 lo = s.lo_m.array() + (r + s.gap_m), span = extent.array() - 2.0 * (r + s.gap_m);
    for (int a = 0; a < s.attempts_per_sphere; ++a) {
      const Vec3 x = lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(span);
      if (keep_out(x, r) || !free_at(x, r)) continue;
      insert(x, r);
      placed.push_back(x);
      placed_r.push_back(r);
      volume += 4.0 / 3.0 * pi * r * r * r;
      break;
    }
  }
  particles.add_many(placed, placed_r, s.density_kgm3, s.material);
  return {n, placed.size(), volume / box_volume};
}

/// \brief Remove the particles that reach into a cylinder (place a pipe in a packing, paper 002).
/// Returns how many were removed.
inline std::size_t remove_inside(ParticleSet& particles, const CylinderKeepOut& cylinder) {
  return particles.erase_if([&](index_t i) { return cylinder(particles.position_m.col(i), particles.radius_m[i]); });
}

}  // namespace pipedem::dem
