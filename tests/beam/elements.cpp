// The Euler-Bernoulli pipe against closed forms (REFERENCES.md, Beam).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <pipedem/beam.hpp>

#include "../support/beam_modes.hpp"

namespace beam_test {
using namespace pipedem;
using namespace pipedem::beam;

// Paper 000's steel pipe: D_o 17.78 cm, D_i 16.90 cm, E 2.0e11 Pa; density 7850 kg/m^3 (not in the paper).
const AnnularSection pipe000 = AnnularSection::from_diameters(0.1778, 0.1690);
const LinearElastic steel{2.0e11, 0.3, 7850.0};

TEST_CASE("annular section: A, I, J and fibres that carry the whole area") {
  const double o = 0.1778, i = 0.1690;
  CHECK(pipe000.area_m2() == doctest::Approx(pi * (o * o - i * i) / 4));
  CHECK(pipe000.second_moment_m4() == doctest::Approx(pi * (o * o * o * o - i * i * i * i) / 64));
  CHECK(pipe000.polar_moment_m4() == doctest::Approx(2 * pipe000.second_moment_m4()));
  const auto f = pipe000.fibres();
  REQUIRE(f.size() == 64);
  double a = 0, sy = 0, iz = 0;
  for (const auto& x : f) {
    a += x.area_m2;
    sy += x.area_m2 * x.z_m;
    iz += x.area_m2 * x.z_m * x.z_m;
  }
  CHECK(a == doctest::Approx(pipe000.area_m2()).epsilon(1e-12));
  CHECK(std::abs(sy) < 1e-15);
  CHECK(iz == doctest::Approx(pipe000.second_moment_m4()).epsilon(0.01));  // lumped at centroids
  CHECK(f[0].z_m > 0);                                                      // fibre 0 at the crown
}

TEST_CASE("cantilever under a tip load: one element gives P L^3/(3EI) and P L^2/(2EI) exactly") {
  const double l = 1.2, p = 1000.0;
  auto m = Model::straight(Vec3::Zero(), Vec3(l, 0, 0), 1, pipe000, steel);
  m.fix(0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  f[Model::dof(1, 1)] = p;   // +y
  f[Model::dof(1, 2)] = -p;  // -z
  const auto u = solve_static(m, f);
  const double ei = steel.young_modulus_pa * pipe000.second_moment_m4();
  CHECK(u[Model::dof(1, 1)] == doctest::Approx(p * l * l * l / (3 * ei)).epsilon(1e-12));
  CHECK(u[Model::dof(1, 5)] == doctest::Approx(p * l * l / (2 * ei)).epsilon(1e-12));    // theta_z = dv/dx
  CHECK(u[Model::dof(1, 2)] == doctest::Approx(-p * l * l * l / (3 * ei)).epsilon(1e-12));
  CHECK(u[Model::dof(1, 4)] == doctest::Approx(p * l * l / (2 * ei)).epsilon(1e-12));    // theta_y = -dw/dx
}

TEST_CASE("a point load inside an element: the nodal displacements are exact (P a^2 (3L - a) / 6EI)") {
  const double l = 2.0, p = 500.0;
  for (double s : {0.25, 0.5, 0.8}) {
    CAPTURE(s);
    auto m = Model::straight(Vec3::Zero(), Vec3(l, 0, 0), 1, pipe000, steel);
    m.fix(0);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
    m.add_point_load(f, 0, s, Vec3(0, 0, -p), Vec3::Zero());
    const auto u = solve_static(m, f);
    const double a = s * l, ei = steel.young_modulus_pa * pipe000.second_moment_m4();
    CHECK(u[Model::dof(1, 2)] == doctest::Approx(-p * a * a * (3 * l - a) / (6 * ei)).epsilon(1e-10));
    // and a point moment c_y at the same point: tip rotation c a / EI
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
    m.add_point_load(g, 0, s, Vec3::Zero(), Vec3(0, 100.0, 0));
    CHECK(solve_static(m, g)[Model::dof(1, 4)] == doctest::Approx(100.0 * a / ei).epsilon(1e-10));
  }
}

TEST_CASE("the pipe's mass is rho A L in every direction, consistent and lumped") {
  auto m = Model::straight(Vec3::Zero(), Vec3(12.0, 0, 0), 100, pipe000, steel);
  const double total = steel.density_kgm3 * pipe000.area_m2() * 12.0;
  for (auto kind : {MassMatrix::consistent, MassMatrix::lumped}) {
    const Eigen::MatrixXd mm = Eigen::MatrixXd(m.mass(kind));
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd ones = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
      for (index_t n = 0; n < m.nodes(); ++n) ones[Model::dof(n, k)] = 1.0;
      CHECK(ones.dot(mm * ones) == doctest::Approx(total).epsilon(1e-13));
    }
  }
}

// Bending frequencies in the x-z plane of a 3 m cantilever of n elements: the (u_z, theta_y) DOFs.
Eigen::VectorXd planar_frequencies(int n, MassMatrix kind) {
  return test::planar_cantilever_frequencies(Model::straight(Vec3::Zero(), Vec3(3.0, 0, 0), n, pipe000, steel), kind);
}

TEST_CASE("cantilever bending frequencies: within 0.5 % at 20 elements, fourth-order convergence") {
  const double l = 3.0, ei = steel.young_modulus_pa * pipe000.second_moment_m4();
  const double rho_a = steel.density_kgm3 * pipe000.area_m2();
  const double beta_l[3] = {1.875104, 4.694091, 7.854757};
  const auto exact = [&](int k) { return beta_l[k] * beta_l[k] * std::sqrt(ei / (rho_a * std::pow(l, 4))); };
  const auto w20 = planar_frequencies(20, MassMatrix::consistent);
  for (int k = 0; k < 3; ++k) CHECK(w20[k] == doctest::Approx(exact(k)).epsilon(0.005));
  // REFERENCES.md: omega_1 sqrt(m L^4 / EI) = 3.5327 (1 element), 3.5177 (2), 3.5161 (4)
  const double scale = std::sqrt(rho_a * std::pow(l, 4) / ei);
  CHECK(planar_frequencies(1, MassMatrix::consistent)[0] * scale == doctest::Approx(3.5327).epsilon(2e-4));
  CHECK(planar_frequencies(2, MassMatrix::consistent)[0] * scale == doctest::Approx(3.5177).epsilon(2e-4));
  CHECK(planar_frequencies(4, MassMatrix::consistent)[0] * scale == doctest::Approx(3.5161).epsilon(2e-4));
  // the third mode's error falls as h^4 under refinement (consistent mass, Hermite elements)
  const double e5 = planar_frequencies(5, MassMatrix::consistent)[2] / exact(2) - 1;
  const double e10 = planar_frequencies(10, MassMatrix::consistent)[2] / exact(2) - 1;
  const double order = std::log2(e5 / e10);
  CAPTURE(e5);
  CAPTURE(e10);
  CHECK(order == doctest::Approx(4.0).epsilon(0.1));
  // lumped mass converges too (from below), at second order
  const auto l20 = planar_frequencies(20, MassMatrix::lumped);
  CHECK(l20[0] == doctest::Approx(exact(0)).epsilon(0.005));
}

// A beam along x on Winkler springs k [N/m^2] in z (nodal springs k times the tributary length).
Model on_springs(double length, int n, double k, double x0 = 0.0) {
  auto m = Model::straight(Vec3(x0, 0, 0), Vec3(x0 + length, 0, 0), n, pipe000, steel);
  const double h = length / n;
  for (index_t node = 0; node < m.nodes(); ++node) {
    const double trib = (node == 0 || node + 1 == m.nodes()) ? 0.5 * h : h;
    m.springs.push_back({node, 2, k * trib});
    m.springs.push_back({node, 1, k * trib});
    m.springs.push_back({node, 0, k * trib});  // hold the axial and torsional rigid motions too
    m.springs.push_back({node, 3, 1.0});
  }
  return m;
}

/// Bending moment at the start node of element e from its end forces (x-z plane), magnitude.
double moment_at_start(const Model& m, const Eigen::VectorXd& u, std::size_t e) {
  const auto& el = m.elements[e];
  Vec12 ue;
  for (int a = 0; a < 12; ++a) ue[a] = u[Model::dof(el[a / 6], a % 6)];
  const Mat3 r = local_axes(m.nodes_m.col(el[0]), m.nodes_m.col(el[1]));
  const double i = m.section.second_moment_m4();
  const Vec12 fl = stiffness_local(m.material.young_modulus_pa, m.material.shear_modulus_pa(), m.section.area_m2(), i, i,
                                   m.section.polar_moment_m4(), m.element_length_m(el)) * (transformation(r) * ue);
  return std::abs(fl[4]);
}

TEST_CASE("infinite beam on Winkler springs under a point load (Hetenyi 1946): w0 and M0 within 1 %") {
  const double ei = steel.young_modulus_pa * pipe000.second_moment_m4();
  const double k = 4 * ei;  // lambda = (k / 4EI)^(1/4) = 1 1/m
  const double lambda = std::pow(k / (4 * ei), 0.25), p = 1e4;
  const int n = 320;          // 16 m, element length 0.05 m = 0.05 / lambda
  auto m = on_springs(16.0, n, k, -8.0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  const index_t mid = n / 2;
  f[Model::dof(mid, 2)] = -p;
  const auto u = solve_static(m, f);
  CHECK(-u[Model::dof(mid, 2)] == doctest::Approx(p * lambda / (2 * k)).epsilon(0.01));
  CHECK(moment_at_start(m, u, mid) == doctest::Approx(p / (4 * lambda)).epsilon(0.01));
  // and along the beam: w(x) = (P lambda / 2k) e^(-lambda x)(cos + sin) at x = 1 m
  const double x = 1.0;
  const double w = p * lambda / (2 * k) * std::exp(-lambda * x) * (std::cos(lambda * x) + std::sin(lambda * x));
  CHECK(-u[Model::dof(mid + 20, 2)] == doctest::Approx(w).epsilon(0.01));
}

TEST_CASE("semi-infinite beam on springs, pinned end displaced by Delta: |M|max = 0.64479 EI lambda^2 Delta") {
  const double ei = steel.young_modulus_pa * pipe000.second_moment_m4();
  const double k = 4 * ei * 16;  // lambda = 2 1/m
  const double lambda = std::pow(k / (4 * ei), 0.25), delta = 0.01;
  const int n = 400;  // 8 m = 16 / lambda, h = 0.02 m
  auto m = on_springs(8.0, n, k);
  m.prescribed.push_back({0, 2, delta});  // the end moves by Delta, its rotation is free
  const auto u = solve_static(m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs())));
  double peak = 0;
  std::size_t at = 0;
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    if (moment_at_start(m, u, e) > peak) {
      peak = moment_at_start(m, u, e);
      at = e;
    }
  CHECK(peak == doctest::Approx(0.64479 * ei * lambda * lambda * delta).epsilon(0.01));
  CHECK(lambda * m.nodes_m(0, m.elements[at][0]) == doctest::Approx(pi / 4).epsilon(0.05));
}

TEST_CASE("bad input throws input_error naming the field") {
  CHECK_THROWS_WITH_AS((AnnularSection{-0.1, 0.01}.validate()), "section.outer_diameter_m = -0.1 is invalid; allowed: finite and > 0",
                       input_error);
  CHECK_THROWS_WITH_AS((AnnularSection{0.1, 0.06}.validate()),
                       "section.wall_thickness_m = 0.06 is invalid; allowed: in (0, outer_diameter_m / 2]", input_error);
  CHECK_THROWS_WITH_AS((LinearElastic{0.0, 0.3, 7850}.validate()),
                       "material.young_modulus_pa = 0 is invalid; allowed: finite and > 0", input_error);
  CHECK_THROWS_WITH_AS(Model::straight(Vec3::Zero(), Vec3::UnitX(), 0, pipe000, steel),
                       "pipe.elements = 0 is invalid; allowed: >= 1", input_error);
  auto free_pipe = Model::straight(Vec3::Zero(), Vec3::UnitX(), 4, pipe000, steel);  // nothing holds it
  CHECK_THROWS_AS(solve_static(free_pipe, Eigen::VectorXd::Zero(30)), input_error);
}
}  // namespace beam_test
