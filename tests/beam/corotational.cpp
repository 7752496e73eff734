// Corotational kinematics against closed-form and published large-rotation solutions.
#include <doctest/doctest.h>

#include <pipedem/beam.hpp>

namespace corotational_test {
using namespace pipedem;
using namespace pipedem::beam;

TEST_CASE("rotation maps: log inverts exp, and the inverse left Jacobian matches a finite difference") {
  const Vec3 w(0.3, -1.1, 2.0);
  CHECK((rotation_log(rotation_exp(w)) - w).norm() < 1e-12);
  const Vec3 d(1e-7, -2e-7, 0.5e-7);
  const Vec3 change = rotation_log(rotation_exp(d) * rotation_exp(w)) - w;
  CHECK((change - inverse_left_jacobian(w) * d).norm() < 1e-12);
}

TEST_CASE("the change of J^-T(w) p matches a central difference, on both sides of the series' threshold") {
  const Vec3 p(0.7, -0.2, 1.3), dw(0.4, 0.9, -0.3);
  for (const double t : {1e-5, 0.03, 0.0999, 0.1001, 0.6, 2.0, 3.0}) {
    const Vec3 w = t * Vec3(1.0, -2.0, 0.5).normalized();
    const double h = 1e-6;
    const Vec3 fd = (inverse_left_jacobian(w + h * dw).transpose() * p - inverse_left_jacobian(w - h * dw).transpose() * p) / (2 * h);
    CAPTURE(t);
    CHECK((InverseLeftJacobianTransposeChange(w, p)(dw) - fd).norm() < 1e-8 * fd.norm() + 1e-12);
  }
}

TEST_CASE("the corotational tangent is the derivative of the element's nodal forces, spins for rotations") {
  // Independent check of the closed-form geometric stiffness: central differences of the force
  // vector along each DOF, rotations applied on the left as exp(h skew(e_k)) R like Newton's spins.
  const auto s = AnnularSection::from_diameters(0.125, 0.1022);
  const LinearElastic mat{1.0e9, 0.4, 950};
  const Vec3 x1(0.1, -0.2, 0.3), x2 = x1 + Vec3(0.8, 0.3, -0.4);
  const ElementGeometry g{x1, x2, (x2 - x1).norm(), local_axes(x1, x2)};
  FibreElement<LinearElastic> element(s, mat, mat.shear_modulus_pa(), g.length_m);
  struct State {
    Vec3 u1, u2, w1, w2;
  };
  const std::array<State, 3> states{{
      {Vec3(1e-4, 0, 0), Vec3(0, 2e-4, -1e-4), Vec3(1e-6, 0, 2e-6), Vec3(0, -3e-6, 1e-6)},     // nearly straight
      {Vec3(0.05, -0.02, 0.1), Vec3(0.12, 0.03, 0.02), Vec3(0.3, -0.2, 0.5), Vec3(0.25, -0.1, 0.35)},  // bent, turned
      {Vec3(-0.3, 0.4, 0.2), Vec3(0.1, 0.2, -0.5), Vec3(1.2, 0.4, -1.9), Vec3(1.1, 0.6, -1.7)}}};   // large rotation
  for (std::size_t c = 0; c < states.size(); ++c) {
    const State& st = states[c];
    const Mat3 r1 = rotation_exp(st.w1), r2 = rotation_exp(st.w2);
    Vec12 d = Vec12::Zero(), force;
    d.segment<3>(0) = st.u1;
    d.segment<3>(6) = st.u2;
    Mat12 tangent, scratch;
    Corotational::respond(element, g, d, r1, r2, force, tangent);
    Mat12 fd;
    for (int j = 0; j < 12; ++j) {
      const int node = j / 6, k = j % 6;
      const double h = k < 3 ? 1e-6 * g.length_m : 1e-6;
      std::array<Vec12, 2> f;
      for (int side = 0; side < 2; ++side) {
        const double sign = side ? 1.0 : -1.0;
        Vec12 dd = d;
        Mat3 s1 = r1, s2 = r2;
        if (k < 3) dd[j] += sign * h;
        else (node == 0 ? s1 : s2) = rotation_exp(sign * h * Vec3::Unit(k - 3)) * (node == 0 ? r1 : r2);
        Corotational::respond(element, g, dd, s1, s2, f[static_cast<std::size_t>(side)], scratch);
      }
      fd.col(j) = (f[1] - f[0]) / (2 * h);
    }
    CAPTURE(c);
    CAPTURE((tangent - fd).cwiseAbs().maxCoeff());
    CHECK((tangent - fd).cwiseAbs().maxCoeff() < 1e-6 * fd.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("a cantilever under an end moment M = 2 pi EI / L curls into a full circle") {
  // Pure bending: curvature M / EI, so the centreline is a circular arc of radius EI / M and the
  // tip returns to the root at M = 2 pi EI / L (REFERENCES.md; a linear beam cannot show it).
  const double l = 1.0, e = 2.0e11;
  const auto s = AnnularSection::from_diameters(0.02, 0.016);
  auto m = Model::straight(Vec3::Zero(), Vec3(l, 0, 0), 20, s, LinearElastic{e, 0.3, 7850});
  m.fix(0);
  const double ei = e * s.second_moment_m4(), m_full = 2.0 * pi * ei / l;
  Pipe<EulerBernoulli, LinearElastic, Corotational, Static> pipe(m, LinearElastic{e, 0.3, 7850});
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  const int steps = 20;
  double worst = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double moment = m_full * k / steps;
    f[Model::dof(20, 4)] = moment;  // about +y: theta_y = -dw/dx > 0 curls the tip toward -z
    pipe.advance(1.0, f);
    const double r = ei / moment, angle = l / r;
    const Vec3 exact(r * std::sin(angle), 0.0, -r * (1.0 - std::cos(angle)));
    worst = std::max(worst, (pipe.node_position_m(20) - exact).norm() / l);
  }
  CAPTURE(worst);
  CHECK(pipe.node_position_m(20).norm() / l < 0.01);  // back at the root
  CHECK(worst < 0.01);                                 // on the arc at every increment
  CHECK((pipe.node_rotation(20) - Mat3::Identity()).norm() < 1e-6);  // turned by 2 pi
}

TEST_CASE("Bathe and Bolourchi (1979): the 45-degree bend under a tip load out of its plane") {
  // R = 100 in, 45 deg arc in the x-y plane, 1 in x 1 in section (A = 1 in^2, I = 1/12 in^4),
  // E = 1e7 psi, nu = 0, GJ = EI (the data set of Bathe and Bolourchi 1979 as used by
  // Simo and Vu-Quoc 1986); tip load 600 lbf along +z. Converted to SI here. The annulus with the
  // same A and I carries the same EA, EI and (nu = 0) GJ = EI.
  const double in = 0.0254, psi = 6894.757293168, lbf = 4.4482216152605;
  const double radius = 100 * in, area = 1 * in * in, inertia = in * in * in * in / 12.0;
  const double o2 = (16.0 * inertia / area + 4.0 * area / pi) / 2.0, i2 = o2 - 4.0 * area / pi;
  const auto s = AnnularSection::from_diameters(std::sqrt(o2), std::sqrt(i2));
  REQUIRE(s.area_m2() == doctest::Approx(area).epsilon(1e-12));
  REQUIRE(s.second_moment_m4() == doctest::Approx(inertia).epsilon(1e-12));
  const LinearElastic mat{1e7 * psi, 0.0, 1.0};
  for (const int n : {8, 16}) {
    Model m{s, mat, Mat3X(3, n + 1), {}, {}, {}};
    for (int k = 0; k <= n; ++k) {
      const double phi = pi / 4.0 * k / n;
      m.nodes_m.col(k) = Vec3(radius * std::sin(phi), radius * (1.0 - std::cos(phi)), 0.0);
      if (k < n) m.elements.push_back({static_cast<index_t>(k), static_cast<index_t>(k + 1)});
    }
    m.fix(0);
    Pipe<EulerBernoulli, LinearElastic, Corotational, Static> pipe(m, mat);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
    const auto tip = static_cast<index_t>(n);
    const std::array<double, 3> loads{300, 450, 600};
    // published tip positions [in] (Bathe and Bolourchi 1979, table 2)
    const std::array<Vec3, 3> published{Vec3(22.5, 59.2, 39.5), Vec3(18.5, 52.9, 48.4), Vec3(15.9, 47.2, 53.4)};
    int step = 0;
    for (int k = 1; k <= 60; ++k) {
      f[Model::dof(tip, 2)] = 600.0 * lbf * k / 60.0;
      pipe.advance(1.0, f);
      if (k % 15 == 0 && k >= 30) {
        const double p = 600.0 * k / 60.0;
        REQUIRE(p == loads[static_cast<std::size_t>(step)]);
        // published as (y, x, z) of the arc in their figure: x toward the arc's centre side
        const Vec3 ref = published[static_cast<std::size_t>(step)];
        const Vec3 mine = pipe.node_position_m(tip) / in;
        const Vec3 ours(mine.y(), mine.x(), mine.z());
        CAPTURE(n);
        CAPTURE(p);
        CAPTURE(ours.transpose());
        CHECK((ours - ref).norm() / ref.norm() < 0.02);
        ++step;
      }
    }
  }
}
}  // namespace corotational_test
