#pragma once
/// \file
/// \brief Per-element outputs of the elastic pipe: axial force, bending moments and the axial
/// strain at crown, invert and springlines, at both ends (signs of ARCHITECTURE.md, Conventions).
#include <array>
#include <vector>

#include "pipedem/beam/fibre_element.hpp"
#include "pipedem/beam/model.hpp"

namespace pipedem::beam {

/// Results at one end of an element (index 0: start node, 1: end node).
struct ElementResult {
  double axial_force_n = 0.0;                 ///< tension positive
  std::array<double, 2> moment_y_nm{};        ///< > 0 stretches the invert (sagging)
  std::array<double, 2> moment_z_nm{};        ///< > 0 stretches the -y springline
  std::array<double, 2> crown_strain{}, invert_strain{}, springline_plus_y_strain{}, springline_minus_y_strain{};
};

/// \brief From the displacements u of `m`: strains eps_0 = u', kappa_y = w'', kappa_z = v'' of the
/// element's shape functions (exact for a linear element under nodal loads), N = EA eps_0,
/// M = EI kappa, surface strain eps_0 - z kappa_y - y kappa_z at z, y = +-D_o/2.
inline std::vector<ElementResult> element_results(const Model& m, const Eigen::VectorXd& u) {
  std::vector<ElementResult> out(m.elements.size());
  const double ea = m.material.young_modulus_pa * m.section.area_m2();
  const double ei = m.material.young_modulus_pa * m.section.second_moment_m4();
  const double r = 0.5 * m.section.outer_diameter_m;
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const auto& el = m.elements[e];
    const Mat12 t = transformation(local_axes(m.nodes_m.col(el[0]), m.nodes_m.col(el[1])));
    Vec12 ug;
    for (int a = 0; a < 12; ++a) ug[a] = u[Model::dof(el[a / 6], a % 6)];
    const Vec12 ul = t * ug;
    auto& res = out[e];
    for (int end = 0; end < 2; ++end) {
      const Eigen::Vector3d s = section_strain_matrix(end, m.element_length_m(el)) * ul;
      res.axial_force_n = ea * s[0];
      res.moment_y_nm[end] = ei * s[1];
      res.moment_z_nm[end] = ei * s[2];
      res.crown_strain[end] = s[0] - r * s[1];
      res.invert_strain[end] = s[0] + r * s[1];
      res.springline_plus_y_strain[end] = s[0] - r * s[2];
      res.springline_minus_y_strain[end] = s[0] + r * s[2];
    }
  }
  return out;
}

}  // namespace pipedem::beam
