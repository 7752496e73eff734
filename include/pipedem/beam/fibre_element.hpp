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
    force.setZero();
    tangent.setZero();
    for (int g = 0; g < 3; ++g) {
      const auto b = section_strain_matrix(points[g], l_);
      const Eigen::Vector3d e = b * u;
      last_[g] = {e[0], e[1], e[2]};
      const SectionForces f = sections_[g].respond(last_[g]);
      const Eigen::Vector3d s(f.axial_n, f.moment_y_nm, f.moment_z_nm);
      force += weights[g] * l_ * (b.transpose() * s);
      tangent += weights[g] * l_ * (b.transpose() * f.tangent * b);
    }
    const double t = gj_ / l_;
    force[3] += t * (u[3] - u[9]);
    force[9] += t * (u[9] - u[3]);
    tangent(3, 3) += t;
    tangent(9, 9) += t;
    tangent(3, 9) -= t;
    tangent(9, 3) -= t;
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
