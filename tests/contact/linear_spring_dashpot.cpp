// Linear spring-dashpot against the analytic single-contact solution (REFERENCES.md, DEM contact).
#include <doctest/doctest.h>

#include <random>

#include "../support/collision.hpp"

namespace lsd_test {
using namespace pipedem;
using Soil = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce>;

constexpr double r = 0.01, m = 0.01, kn = 1e5, v = 0.5;
constexpr double m_eff = m / 2;

struct Analytic {
  double zeta, omega_d, t_c, t_c_no_tension;
};
Analytic analytic(double e) {
  const double zeta = contact::damping_ratio_from_restitution(e);
  const double w0 = std::sqrt(kn / m_eff), wd = w0 * std::sqrt(1 - zeta * zeta);
  // Schwager and Poeschel (2007): the force reaches zero before the overlap does.
  const double tc2 = (pi - std::atan(2 * zeta * std::sqrt(1 - zeta * zeta) / (1 - 2 * zeta * zeta))) / wd;
  return {zeta, wd, pi / wd, tc2};
}

test::CollisionResult run(double e, bool no_tension, double dt_fraction, double phase) {
  Soil soil;
  soil.law.normal_stiffness_npm = kn;
  soil.law.normal_damping_nspm = contact::LinearSpringDashpot::damping_for_restitution(e, kn, m_eff);
  soil.law.no_tension = no_tension;
  const double cn = soil.law.normal_damping_nspm;
  const double dt = analytic(e).t_c * dt_fraction;
  return test::collide(soil, r, m, v, dt, phase, no_tension, [cn](double ov, double rate) { return kn * ov + cn * rate; });
}

// The no-tension restitution and duration from REFERENCES.md's table (Schwager and Poeschel 2007).
struct Row {
  double e, e_no_tension, tc_ratio;
};
constexpr Row table[] = {{0.9, 0.9020, 0.9787}, {0.5, 0.5503, 0.8618}, {0.2, 0.3249, 0.6986}};

TEST_CASE("linear law: restitution and duration, contact ends at zero overlap") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  for (const Row& row : table) {
    const double tol = row.e < 0.3 ? 0.08 : 0.02;
    CAPTURE(row.e);
    const auto res = run(row.e, false, 1.0 / 50, phase(rng));
    CHECK(res.restitution == doctest::Approx(row.e).epsilon(tol));
    CHECK(res.duration_s == doctest::Approx(analytic(row.e).t_c).epsilon(tol));
  }
}

TEST_CASE("linear law: restitution and duration, contact ends when the force reaches zero") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  for (const Row& row : table) {
    const double tol = row.e < 0.3 ? 0.08 : 0.02;
    CAPTURE(row.e);
    const auto res = run(row.e, true, 1.0 / 50, phase(rng));
    CHECK(res.restitution == doctest::Approx(row.e_no_tension).epsilon(tol));
    CHECK(res.duration_s == doctest::Approx(analytic(row.e).t_c * row.tc_ratio).epsilon(tol));
    // the closed form agrees with the table
    CHECK(analytic(row.e).t_c_no_tension / analytic(row.e).t_c == doctest::Approx(row.tc_ratio).epsilon(1e-3));
  }
}

TEST_CASE("linear law: strong damping (e = 0.2) within 1 % at t_c/400, first-order convergence") {
  for (bool no_tension : {false, true}) {
    CAPTURE(no_tension);
    const double e_ref = no_tension ? 0.3249 : 0.2;
    const double tc_ref = analytic(0.2).t_c * (no_tension ? 0.6986 : 1.0);
    const auto fine = run(0.2, no_tension, 1.0 / 400, 0.37);
    CHECK(fine.restitution == doctest::Approx(e_ref).epsilon(0.01));
    CHECK(fine.duration_s == doctest::Approx(tc_ref).epsilon(0.01));
    // halving dt halves the error of the restitution: first order (observed order 0.8-1.2)
    double err[3];
    for (int k = 0; k < 3; ++k) err[k] = std::abs(run(0.2, no_tension, 1.0 / (50 << k), 0.37).restitution - e_ref);
    const double order1 = std::log2(err[0] / err[1]), order2 = std::log2(err[1] / err[2]);
    CAPTURE(err[0]);
    CAPTURE(err[1]);
    CAPTURE(err[2]);
    CHECK(order1 == doctest::Approx(1.0).epsilon(0.25));
    CHECK(order2 == doctest::Approx(1.0).epsilon(0.25));
  }
}

TEST_CASE("linear law: an undamped collision conserves energy to 1e-6 at dt = t_c/200") {
  const auto res = run(1.0, false, 1.0 / 200, 0.61);
  CHECK(std::abs(res.energy_ratio - 1.0) < 1e-6);
  CHECK(res.duration_s == doctest::Approx(analytic(1.0).t_c).epsilon(0.005));
}

}  // namespace lsd_test
