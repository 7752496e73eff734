#pragma once
/// \file
/// \brief The 3D Euler-Bernoulli beam element: 12 DOF, local stiffness, consistent and lumped mass,
/// the local frame, and consistent nodal loads of a point force (Przemieniecki 1968; Cook et al. 2002).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "pipedem/core/types.hpp"

namespace pipedem::beam {

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat3 = Eigen::Matrix3d;

/// DOF order per node: u_x, u_y, u_z, theta_x, theta_y, theta_z (local or global axes).
inline constexpr int dofs_per_node = 6;

/// \brief Rows are the element's local axes: x along the element (node 1 to 2), y and z normal to
/// it; for an element along global x, local y and z are global y and z.
inline Mat3 local_axes(const Vec3& x1, const Vec3& x2) {
  const Vec3 e1 = (x2 - x1).normalized();
  const Vec3 ref = std::abs(e1.z()) < 0.99 ? Vec3::UnitZ() : Vec3::UnitY();
  const Vec3 e2 = ref.cross(e1).normalized();
  const Vec3 e3 = e1.cross(e2);
  Mat3 r;
  r.row(0) = e1;
  r.row(1) = e2;
  r.row(2) = e3;
  return r;
}

/// 12 x 12 rotation: local DOFs = T global DOFs.
inline Mat12 transformation(const Mat3& r) {
  Mat12 t = Mat12::Zero();
  for (int b = 0; b < 4; ++b) t.block<3, 3>(3 * b, 3 * b) = r;
  return t;
}

/// \brief Local stiffness of a 3D Euler-Bernoulli element of length L: axial EA/L, torsion GJ/L,
/// bending EI_z in the x-y plane (u_y, theta_z) and EI_y in the x-z plane (u_z, theta_y).
inline Mat12 stiffness_local(double e, double g, double area, double iy, double iz, double j, double l) {
  Mat12 k = Mat12::Zero();
  const double ea = e * area / l, gj = g * j / l;
  k(0, 0) = k(6, 6) = ea;
  k(0, 6) = k(6, 0) = -ea;
  k(3, 3) = k(9, 9) = gj;
  k(3, 9) = k(9, 3) = -gj;
  const double l2 = l * l, l3 = l2 * l;
  // x-y plane: v = u_y (1, 7), theta_z (5, 11)
  const double z = e * iz;
  const int v[4] = {1, 5, 7, 11};
  const double kv[4][4] = {{12 * z / l3, 6 * z / l2, -12 * z / l3, 6 * z / l2},
                           {6 * z / l2, 4 * z / l, -6 * z / l2, 2 * z / l},
                           {-12 * z / l3, -6 * z / l2, 12 * z / l3, -6 * z / l2},
                           {6 * z / l2, 2 * z / l, -6 * z / l2, 4 * z / l}};
  // x-z plane: w = u_z (2, 8), theta_y (4, 10), with theta_y = -dw/dx
  const double y = e * iy;
  const int w[4] = {2, 4, 8, 10};
  const double kw[4][4] = {{12 * y / l3, -6 * y / l2, -12 * y / l3, -6 * y / l2},
                           {-6 * y / l2, 4 * y / l, 6 * y / l2, 2 * y / l},
                           {-12 * y / l3, 6 * y / l2, 12 * y / l3, 6 * y / l2},
                           {-6 * y / l2, 2 * y / l, 6 * y / l2, 4 * y / l}};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      k(v[a], v[b]) = kv[a][b];
      k(w[a], w[b]) = kw[a][b];
    }
  return k;
}

/// \brief Consistent mass (cubic Hermite shape functions for bending, linear for axial and
/// torsion): rho A L / 420 [156 22L 54 -13L; ...]; torsion with the polar inertia rho J.
inline Mat12 consistent_mass_local(double rho, double area, double j, double l) {
  Mat12 m = Mat12::Zero();
  const double ml = rho * area * l;
  m(0, 0) = m(6, 6) = ml / 3.0;
  m(0, 6) = m(6, 0) = ml / 6.0;
  const double it = rho * j * l;
  m(3, 3) = m(9, 9) = it / 3.0;
  m(3, 9) = m(9, 3) = it / 6.0;
  const double c = ml / 420.0, l2 = l * l;
  const int v[4] = {1, 5, 7, 11};
  const double mv[4][4] = {{156, 22 * l, 54, -13 * l}, {22 * l, 4 * l2, 13 * l, -3 * l2},
                           {54, 13 * l, 156, -22 * l}, {-13 * l, -3 * l2, -22 * l, 4 * l2}};
  const int w[4] = {2, 4, 8, 10};
  const double mw[4][4] = {{156, -22 * l, 54, 13 * l}, {-22 * l, 4 * l2, -13 * l, -3 * l2},
                           {54, -13 * l, 156, 22 * l}, {13 * l, -3 * l2, 22 * l, 4 * l2}};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      m(v[a], v[b]) = c * mv[a][b];
      m(w[a], w[b]) = c * mw[a][b];
    }
  return m;
}

/// \brief Lumped mass by HRZ (Hinton, Rock and Zienkiewicz 1976): the diagonal of the consistent
/// matrix scaled so each direction carries the element's whole mass; rotations get rho A L^3 / 78.
inline Mat12 lumped_mass_local(double rho, double area, double j, double l) {
  Mat12 m = Mat12::Zero();
  const double ml = rho * area * l;
  for (int n = 0; n < 2; ++n) {
    for (int k = 0; k < 3; ++k) m(6 * n + k, 6 * n + k) = 0.5 * ml;
    m(6 * n + 3, 6 * n + 3) = 0.5 * rho * j * l;
    m(6 * n + 4, 6 * n + 4) = m(6 * n + 5, 6 * n + 5) = ml * l * l / 78.0;
  }
  return m;
}

/// \brief Consistent nodal loads (local axes) of a force f and moment c (local axes) at a fraction
/// s in [0, 1] along the element: the Hermite shape functions for bending, linear for axial and
/// torsion; a transverse force's nodal forces and moments are the shape-function values.
inline Vec12 point_load_local(const Vec3& f, const Vec3& c, double s, double l) {
  const double n1 = 1 - s, n2 = s;
  const double h1 = 1 - 3 * s * s + 2 * s * s * s, h2 = l * (s - 2 * s * s + s * s * s);
  const double h3 = 3 * s * s - 2 * s * s * s, h4 = l * (-s * s + s * s * s);
  // derivatives (d/dx) of the Hermite functions, for a point moment
  const double d1 = (-6 * s + 6 * s * s) / l, d2 = 1 - 4 * s + 3 * s * s, d3 = (6 * s - 6 * s * s) / l, d4 = -2 * s + 3 * s * s;
  Vec12 q = Vec12::Zero();
  q(0) = n1 * f.x();
  q(6) = n2 * f.x();
  q(3) = n1 * c.x();
  q(9) = n2 * c.x();
  // x-y plane: v with rotation theta_z = dv/dx
  q(1) = h1 * f.y() + d1 * c.z();
  q(5) = h2 * f.y() + d2 * c.z();
  q(7) = h3 * f.y() + d3 * c.z();
  q(11) = h4 * f.y() + d4 * c.z();
  // x-z plane: w with theta_y = -dw/dx; a moment c_y does work c_y theta_y = -c_y dw/dx
  q(2) = h1 * f.z() - d1 * c.y();
  q(4) = -h2 * f.z() + d2 * c.y();
  q(8) = h3 * f.z() - d3 * c.y();
  q(10) = -h4 * f.z() + d4 * c.y();
  return q;
}

}  // namespace pipedem::beam
