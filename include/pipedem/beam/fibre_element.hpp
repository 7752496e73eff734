#pragma once
/// \file
/// \brief A displacement-based Euler-Bernoulli element whose sections are fibre sections: axial
/// strain from linear shape functions, curvatures from the Hermite functions, sections at three
/// Gauss-Lobatto points (both ends and the middle, so a plastic hinge can form at a node), elastic
/// torsion. Small displacements (Hughes 2000; Spacone et al. 1996 for fibre elements).
#include <array>

#include "pipedem/beam/euler_bernoulli.hpp"
#include "pipedem/beam/fibre_section.hpp"

namespace pipedem::beam {

/// \brief Maps local element DOFs to the section strains (eps_0, kappa_y = w'', kappa_z = v'') at
/// fraction s of the length L, with theta_y = -w' and theta_z = v'.
inline Eigen::Matrix<double, 3, 12> section_strain_matrix(double s, double l) {
  Eigen::Matrix<double, 3, 12> b = Eigen::Matrix<double, 3, 12>::Zero();
  b(0, 0) = -1.0 / l;
  b(0, 6) = 1.0 / l;
  const double h1 = (-6 + 12 * s) / (l * l), h2 = (-4 + 6 * s) / l, h3 = (6 - 12 * s) / (l * l), h4 = (-2 + 6 * s) / l;
  b(1, 2) = h1;   // w1
  b(1, 4) = -h2;  // theta_y1 = -w'1
  b(1, 8) = h3;
  b(1, 10) = -h4;
  b(2, 1) = h1;  // v1
  b(2, 5) = h2;  // theta_z1 = v'1
  b(2, 7) = h3;
  b(2, 11) = h4;
  return b;
}

/// \brief One element: three fibre sections of `Material` and the elastic torsion G J.
template <class Material>
class FibreElement {
 public:
  static constexpr std::array<double, 3> points{0.0, 0.5, 1.0};
  static constexpr std::array<double, 3> weights{1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};

  FibreElement(const AnnularSection& s, const Material& m, double shear_modulus_pa, double length_m)
      : sections_{FibreSection<Material>(s, m), FibreSection<Material>(s, m), FibreSection<Material>(s, m)},
        gj_(shear_modulus_pa * s.polar_moment_m4()),
        l_(length_m) {}

  /// Internal force and tangent (local axes) at local displacements u; the sections keep their
  /// trial history until commit().
  void respond(const Vec12& u, Vec12& force, Mat12& tangent) {
    // rows of the strain matrix touch 2, 4 and 4 DOFs: sum over those only
    static constexpr std::array<std::array<int, 4>, 3> dof{{{0, 6, 0, 6}, {2, 4, 8, 10}, {1, 5, 7, 11}}};
    static constexpr std::array<int, 3> count{2, 4, 4};
    force.setZero();
    tangent.setZero();
    for (int g = 0; g < 3; ++g) {
      const auto b = section_strain_matrix(points[static_cast<std::size_t>(g)], l_);
      const Eigen::Vector3d e = b * u;
      last_[static_cast<std::size_t>(g)] = {e[0], e[1], e[2]};
      const SectionForces f = sections_[static_cast<std::size_t>(g)].respond(last_[static_cast<std::size_t>(g)]);
      const double w = weights[static_cast<std::size_t>(g)] * l_;
      const Eigen::Vector3d sf(f.axial_n, f.moment_y_nm, f.moment_z_nm);
      for (int r = 0; r < 3; ++r) {
        const auto& dr = dof[static_cast<std::size_t>(r)];
        for (int i = 0; i < count[static_cast<std::size_t>(r)]; ++i) force[dr[static_cast<std::size_t>(i)]] += w * b(r, dr[static_cast<std::size_t>(i)]) * sf[r];
        for (int c = 0; c < 3; ++c) {
          const double d = w * f.tangent(r, c);
          if (d == 0.0) continue;
          const auto& dc = dof[static_cast<std::size_t>(c)];
          for (int i = 0; i < count[static_cast<std::size_t>(r)]; ++i) {
            const int a = dr[static_cast<std::size_t>(i)];
            const double da = d * b(r, a);
            for (int j = 0; j < count[static_cast<std::size_t>(c)]; ++j) tangent(a, dc[static_cast<std::size_t>(j)]) += da * b(c, dc[static_cast<std::size_t>(j)]);
          }
        }
      }
    }
    const double t = gj_ / l_;
    force[3] += t * (u[3] - u[9]);
    force[9] += t * (u[9] - u[3]);
    tangent(3, 3) += t;
    tangent(9, 9) += t;
    tangent(3, 9) -= t;
    tangent(9, 3) -= t;
  }
  /// The three integration sections (at 0, L/2, L).
  const std::array<FibreSection<Material>, 3>& sections() const { return sections_; }
  /// The sections' plastic history and last strains, for checkpoints.
  template <class Archive>
  void state(Archive& ar) {
    ar(sections_, last_);
  }
  void commit() {
    for (auto& s : sections_) s.commit();
  }
  const FibreSection<Material>& section(int g) const { return sections_[static_cast<std::size_t>(g)]; }
  const SectionStrain& strain(int g) const { return last_[static_cast<std::size_t>(g)]; }

 private:
  std::array<FibreSection<Material>, 3> sections_;
  std::array<SectionStrain, 3> last_{};
  double gj_, l_;
};

}  // namespace pipedem::beam
