// Explicit central difference: its step estimate against the highest frequency from a dense
// eigen-solve, stable at 0.9 of the analytic limit, divergent at 1.2x (REFERENCES.md, issue 3).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <pipedem/beam.hpp>

#include "../support/beam_modes.hpp"

namespace central_difference_test {
using namespace pipedem;
using namespace pipedem::beam;

struct Setup {
  Model m;
  SparseMatrix k, mass;
  double omega_max;
};

Setup paper000_pipe(int n = 100) {
  // paper 000: 100 elements of 12 cm, D_o 17.78 cm, D_i 16.90 cm, E 2e11 Pa; density 7850 (not given)
  Setup s{Model::straight(Vec3::Zero(), Vec3(0.12 * n, 0, 0), n, AnnularSection::from_diameters(0.1778, 0.1690),
                          LinearElastic{2.0e11, 0.3, 7850.0}),
          {}, {}, 0.0};
  s.m.fix(0);
  s.m.fix(static_cast<index_t>(n));
  s.k = s.m.stiffness();
  s.mass = s.m.mass(MassMatrix::lumped);
  // independent: the dense generalised eigenproblem of the free DOFs
  std::vector<Eigen::Index> free;
  for (Eigen::Index g = 6; g < static_cast<Eigen::Index>(s.m.dofs()) - 6; ++g) free.push_back(g);
  s.omega_max = test::frequencies_over(s.k, s.mass, free).maxCoeff();
  return s;
}

double analytic_limit(double w, double alpha, double beta) {
  const double z = alpha / (2 * w) + beta * w / 2;
  return 2 / w * (std::sqrt(1 + z * z) - z);
}

/// Peak |u| over the first and the second half of 4000 steps, relative to the start: a stable run
/// has no secular growth (second <= first), an unstable one grows without bound.
struct Growth {
  double first, second;
};
Growth growth(const Setup& s, double dt, double alpha, double beta) {
  LinearCentralDifference cd;
  cd.setup(s.k, s.mass, alpha, beta, s.m.prescribed, dt, true);
  const auto n = static_cast<Eigen::Index>(s.m.dofs());
  LinearCentralDifference::State st{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (index_t node = 1; node + 1 < s.m.nodes(); ++node) st.u[Model::dof(node, 2)] = 1e-6 * (node % 2 ? 1 : -1);
  const double u0 = st.u.cwiseAbs().maxCoeff();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Growth g{0, 0};
  for (int k = 0; k < 4000; ++k) {
    cd.step(st, zero, zero);
    const double a = st.u.cwiseAbs().maxCoeff() / u0;
    (k < 2000 ? g.first : g.second) = std::max(k < 2000 ? g.first : g.second, std::isfinite(a) ? a : 1e300);
  }
  return g;
}

void check_stability(const Setup& s, double limit, double alpha, double beta) {
  const auto stable = growth(s, 0.9 * limit, alpha, beta);
  CHECK(stable.second <= 1.01 * stable.first);  // bounded: no growth from the first half to the second
  CHECK(stable.second < 100);
  CHECK(growth(s, 1.2 * limit, alpha, beta).first > 1e3);
}

TEST_CASE("undamped: estimate within 10 % of 2 / omega_max, bounded at 0.9x, divergent at 1.2x") {
  const auto s = paper000_pipe();
  const double limit = analytic_limit(s.omega_max, 0, 0);
  CHECK(LinearCentralDifference::stable_step_s(s.k, s.mass, 0, 0, s.m.prescribed) == doctest::Approx(limit).epsilon(0.10));
  CHECK(LinearCentralDifference::stable_step_s(s.k, s.mass, 0, 0, s.m.prescribed) <= limit);
  check_stability(s, limit, 0, 0);
}

TEST_CASE("with paper 000's Rayleigh damping the limit falls to 8.5e-8 s; the paper's 4e-6 s is refused") {
  const auto s = paper000_pipe();
  const double alpha = 1.631, beta = 0.1083e-3;
  const double limit = analytic_limit(s.omega_max, alpha, beta);
  const double estimate = LinearCentralDifference::stable_step_s(s.k, s.mass, alpha, beta, s.m.prescribed);
  CHECK(estimate == doctest::Approx(limit).epsilon(0.10));
  CHECK(limit < 1e-7);  // beta omega_max / 2 = 23: the stiffness-proportional dashpot rules
  check_stability(s, limit, alpha, beta);
  LinearCentralDifference cd;
  CHECK_THROWS_AS(cd.setup(s.k, s.mass, alpha, beta, s.m.prescribed, 4e-6), input_error);
  try {
    cd.setup(s.k, s.mass, alpha, beta, s.m.prescribed, 4e-6);
  } catch (const input_error& e) {
    CHECK(std::string(e.what()).find("central_difference.dt_s = 4e-06 is invalid") == 0);
  }
}
}  // namespace central_difference_test
