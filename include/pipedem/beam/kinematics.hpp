#pragma once
/// \file
/// \brief Kinematics policies of a pipe element: how the nodal displacements and rotations become
/// the element's local deformations, and how its local forces return to the nodes.
///
/// SmallDisplacement: the local displacements are T d with the initial frame T (rotations add).
/// Corotational: a frame follows each element's chord and the mean of its nodal triads; the
/// element deforms in that frame by its elongation and the two end rotations relative to it, so
/// rigid motions of any size cost nothing and the small-strain element (fibres and all) is reused
/// (Crisfield 1990; Battini and Pacoste 2002, with the frame's twist from the mean nodal triad).
#include <array>

#include "pipedem/beam/euler_bernoulli.hpp"
#include "pipedem/beam/rotation.hpp"

namespace pipedem::beam {

/// An element's initial geometry: end positions, length and axes (rows, as local_axes()).
struct ElementGeometry {
  Vec3 x1_m, x2_m;
  double length_m;
  Mat3 axes;
};

/// \brief Linear kinematics: f = T^T f_l(T d), K = T^T K_l T. Rotation DOFs are small rotation angles.
struct SmallDisplacement {
  static constexpr bool symmetric_tangent = true;
  static constexpr bool finite_rotations = false;

  template <class Element>
  static void respond(Element& element, const ElementGeometry& g, const Vec12& d, const Mat3&, const Mat3&, Vec12& force,
                      Mat12& tangent) {
    Vec12 dl, fl;
    for (int b = 0; b < 4; ++b) dl.segment<3>(3 * b) = g.axes * d.segment<3>(3 * b);
    Mat12 kl;
    element.respond(dl, fl, kl);
    for (int b = 0; b < 4; ++b) force.segment<3>(3 * b) = g.axes.transpose() * fl.segment<3>(3 * b);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        tangent.block<3, 3>(3 * a, 3 * b) = g.axes.transpose() * kl.block<3, 3>(3 * a, 3 * b) * g.axes;
  }
};

/// \brief Corotational kinematics for large displacements and rotations with small strains. The
/// rotation DOFs are spins: a Newton correction w turns a nodal triad R into exp(skew(w)) R, and
/// the nodal moments are conjugate to them. The tangent is B^T K_l B plus the geometric part
/// d(B^T)/dd p at fixed local forces p, both in closed form; it is not symmetric away from
/// equilibrium, so the pipe factorises it with LU.
struct Corotational {
  static constexpr bool symmetric_tangent = false;
  static constexpr bool finite_rotations = true;

  /// The current frame of an element and its local deformations.
  struct Frame {
    Mat3 axes;          ///< columns e1 (chord), e2, e3
    Vec3 q, q1, q2;     ///< mean and nodal second axes that fix the twist
    double length_m;    ///< current chord
    double elongation_m;  ///< current minus initial chord, without cancellation
    Vec3 theta1, theta2;  ///< end rotations relative to the frame, in frame components
  };

  static Frame frame(const ElementGeometry& g, const Vec3& u1, const Vec3& u2, const Mat3& r1, const Mat3& r2) {
    Frame f;
    const Vec3 initial = g.x2_m - g.x1_m, du = u2 - u1, chord = initial + du;
    f.length_m = chord.norm();
    // l - l0 = (l^2 - l0^2) / (l + l0) keeps its digits when the elongation is tiny
    f.elongation_m = (2.0 * initial.dot(du) + du.squaredNorm()) / (f.length_m + g.length_m);
    const Vec3 e1 = chord / f.length_m;
    const Mat3 t1 = r1 * g.axes.transpose(), t2 = r2 * g.axes.transpose();  // nodal triads
    f.q1 = t1.col(1);
    f.q2 = t2.col(1);
    f.q = 0.5 * (f.q1 + f.q2);
    const Vec3 e3 = e1.cross(f.q).normalized();
    f.axes.col(0) = e1;
    f.axes.col(1) = e3.cross(e1);
    f.axes.col(2) = e3;
    f.theta1 = rotation_log(f.axes.transpose() * t1);
    f.theta2 = rotation_log(f.axes.transpose() * t2);
    return f;
  }

  /// The spin of the frame, in frame components, as rows over the 12 DOFs (dx1, w1, dx2, w2).
  /// Row 0 (the twist about e1) follows the mean second axis q; rows 1 and 2 the chord.
  static Eigen::Matrix<double, 3, 12> frame_spin(const Frame& f) {
    const Vec3 e2 = f.axes.col(1), e3 = f.axes.col(2);
    const double l = f.length_m, qe1 = f.q.dot(f.axes.col(0)), qe2 = f.q.dot(e2);
    Eigen::Matrix<double, 3, 12> w = Eigen::Matrix<double, 3, 12>::Zero();
    w.block<1, 3>(0, 0) = qe1 / (l * qe2) * e3.transpose();
    w.block<1, 3>(0, 6) = -qe1 / (l * qe2) * e3.transpose();
    w.block<1, 3>(0, 3) = f.q1.cross(e3).transpose() / (2.0 * qe2);
    w.block<1, 3>(0, 9) = f.q2.cross(e3).transpose() / (2.0 * qe2);
    w.block<1, 3>(1, 0) = e3.transpose() / l;
    w.block<1, 3>(1, 6) = -e3.transpose() / l;
    w.block<1, 3>(2, 0) = -e2.transpose() / l;
    w.block<1, 3>(2, 6) = e2.transpose() / l;
    return w;
  }

  /// \brief d(elongation, theta1, theta2) / d(dx1, w1, dx2, w2): 7 x 12, given the frame's spin w.
  static Eigen::Matrix<double, 7, 12> deformation_matrix(const Frame& f, const Eigen::Matrix<double, 3, 12>& w) {
    const Vec3 e1 = f.axes.col(0);
    Eigen::Matrix<double, 7, 12> b = Eigen::Matrix<double, 7, 12>::Zero();
    b.block<1, 3>(0, 0) = -e1.transpose();
    b.block<1, 3>(0, 6) = e1.transpose();
    Eigen::Matrix<double, 3, 12> phi1 = -w, phi2 = -w;  // spins of the end triads relative to the frame
    phi1.block<3, 3>(0, 3) += f.axes.transpose();
    phi2.block<3, 3>(0, 9) += f.axes.transpose();
    b.block<3, 12>(1, 0) = inverse_left_jacobian(f.theta1) * phi1;
    b.block<3, 12>(4, 0) = inverse_left_jacobian(f.theta2) * phi2;
    return b;
  }
  static Eigen::Matrix<double, 7, 12> deformation_matrix(const Frame& f) { return deformation_matrix(f, frame_spin(f)); }

  /// \brief The geometric stiffness d(B^T p)/dd at fixed local forces p (axial force, end moments),
  /// in closed form: B^T p = -e1 N, e1 N at the nodes' translations plus, for each end i,
  /// Phi_i^T J^-T(theta_i) p_i with Phi_i = (E^T at node i's spin) - W. Along each DOF the frame
  /// E turns by its spin E W (so de_k = (E W) x e_k), q_i by the nodal spin, theta_i by B's rows,
  /// and W's coefficients follow by the product rule. The translations enter only through the chord,
  /// so node 2's columns are node 1's negated. Checked against central differences of the force in
  /// tests/beam/corotational.cpp.
  static Mat12 geometric_tangent(const Frame& f, const Eigen::Matrix<double, 3, 12>& w,
                                 const Eigen::Matrix<double, 7, 12>& b, const Eigen::Matrix<double, 7, 1>& p) {
    const Mat3& e = f.axes;
    const Vec3 e1 = e.col(0), e2 = e.col(1), e3 = e.col(2);
    const double l = f.length_m, qe1 = f.q.dot(e1), qe2 = f.q.dot(e2), a = qe1 / (l * qe2);
    const Vec3 s1 = f.q1.cross(e3) / (2.0 * qe2), s2 = f.q2.cross(e3) / (2.0 * qe2);
    const Vec3 p1 = p.segment<3>(1), p2 = p.segment<3>(4);
    const Vec3 m1 = inverse_left_jacobian(f.theta1).transpose() * p1, m2 = inverse_left_jacobian(f.theta2).transpose() * p2;
    const Vec3 m = m1 + m2;  // what W^T meets
    const InverseLeftJacobianTransposeChange change1(f.theta1, p1), change2(f.theta2, p2);
    Mat12 k;
    for (int j = 0; j < 12; ++j) {
      if (j >= 6 && j < 9) {
        k.col(j) = -k.col(j - 6);
        continue;
      }
      const Vec3 spin = e * w.col(j);  // the frame's, in global components
      const Vec3 de1 = spin.cross(e1), de2 = spin.cross(e2), de3 = spin.cross(e3);
      const double dl = j < 3 ? -e1[j] : 0.0;
      const Vec3 dq1 = (j >= 3 && j < 6) ? Vec3(Vec3::Unit(j - 3).cross(f.q1)) : Vec3::Zero();
      const Vec3 dq2 = j >= 9 ? Vec3(Vec3::Unit(j - 9).cross(f.q2)) : Vec3::Zero();
      const Vec3 dq = 0.5 * (dq1 + dq2);
      const double dqe1 = dq.dot(e1) + f.q.dot(de1), dqe2 = dq.dot(e2) + f.q.dot(de2);
      const double da = (dqe1 - a * (dl * qe2 + l * dqe2)) / (l * qe2);
      const Vec3 ds1 = (dq1.cross(e3) + f.q1.cross(de3)) / (2.0 * qe2) - s1 * (dqe2 / qe2);
      const Vec3 ds2 = (dq2.cross(e3) + f.q2.cross(de3)) / (2.0 * qe2) - s2 * (dqe2 / qe2);
      // -(dW)^T m: W's node-1 translation block is a e3 (row 0), e3 / l (row 1), -e2 / l (row 2)
      const Vec3 dw_t = m[0] * (da * e3 + a * de3) + m[1] * (de3 - e3 * (dl / l)) / l - m[2] * (de2 - e2 * (dl / l)) / l;
      Vec12 col = Vec12::Zero();
      col.segment<3>(0) = -dw_t - p[0] * de1;
      col.segment<3>(6) = dw_t + p[0] * de1;
      col.segment<3>(3) = -m[0] * ds1;
      col.segment<3>(9) = -m[0] * ds2;
      // the end rotations' change through J^-T, and E turning under the fixed m_i
      const Vec3 dm1 = change1(b.block<3, 1>(1, j)), dm2 = change2(b.block<3, 1>(4, j));
      const Vec3 wf = w.col(j);
      col.segment<3>(3) += e * (dm1 + wf.cross(m1));
      col.segment<3>(9) += e * (dm2 + wf.cross(m2));
      col -= w.transpose() * (dm1 + dm2);
      k.col(j) = col;
    }
    return k;
  }

  template <class Element>
  static void respond(Element& element, const ElementGeometry& g, const Vec12& d, const Mat3& r1, const Mat3& r2, Vec12& force,
                      Mat12& tangent) {
    const Vec3 u1 = d.segment<3>(0), u2 = d.segment<3>(6);
    const Frame f = frame(g, u1, u2, r1, r2);
    Vec12 dl = Vec12::Zero(), fl;
    dl.segment<3>(3) = f.theta1;
    dl[6] = f.elongation_m;
    dl.segment<3>(9) = f.theta2;
    Mat12 kl;
    element.respond(dl, fl, kl);
    constexpr std::array<int, 7> pick{6, 3, 4, 5, 9, 10, 11};
    Eigen::Matrix<double, 7, 1> p;
    Eigen::Matrix<double, 7, 7> kp;
    for (int a = 0; a < 7; ++a) {
      p[a] = fl[pick[a]];
      for (int c = 0; c < 7; ++c) kp(a, c) = kl(pick[a], pick[c]);
    }
    const Eigen::Matrix<double, 3, 12> w = frame_spin(f);
    const Eigen::Matrix<double, 7, 12> b = deformation_matrix(f, w);
    force = b.transpose() * p;
    tangent = b.transpose() * kp * b + geometric_tangent(f, w, b, p);
  }
};

}  // namespace pipedem::beam
