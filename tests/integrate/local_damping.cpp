// Local non-viscous damping (Cundall 1987) on a linear oscillator: moving away from equilibrium the
// force is scaled by (1 + lambda), coming back by (1 - lambda), so each pass through equilibrium
// the speed falls by sqrt((1 - lambda) / (1 + lambda)) exactly (energy of two linear springs).
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

namespace local_damping_test {
using namespace pipedem;

TEST_CASE("local damping: speed ratio sqrt((1 - lambda)/(1 + lambda)) per half cycle") {
  for (double lambda : {0.1, 0.2, 0.5}) {
    CAPTURE(lambda);
    dem::Soil<contact::LinearSpringDashpot, none, integrate::LocalDamping<>, search::BruteForce> soil;
    const double kn = 1e5, r = 0.01, rho = 2500, g = 9.81;
    soil.law = {.normal_stiffness_npm = kn};
    soil.integrator.coefficient = lambda;
    const double m = rho * 4.0 / 3.0 * pi * r * r * r;
    const double z_eq = r - m * g / kn;
    soil.particles.add(Vec3(0, 0, z_eq), r, rho, Vec3(0, 0, 0.01));  // through equilibrium, upward
    soil.walls.push_back(walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ()));
    soil.time_step.time_step_s = 2 * std::sqrt(m / kn) / 400;
    // speed at successive crossings of z_eq, interpolated between steps
    std::vector<double> speeds;
    double z_prev = z_eq, v_prev = 0.01;
    while (speeds.size() < 5) {
      soil.step();
      const double z = soil.particles.position_m(2, 0), v = soil.particles.velocity_mps(2, 0);
      if ((z - z_eq) * (z_prev - z_eq) < 0) {
        const double f = (z_eq - z_prev) / (z - z_prev);
        speeds.push_back(std::abs(v_prev + f * (v - v_prev)));
      }
      z_prev = z;
      v_prev = v;
    }
    const double expected = std::sqrt((1 - lambda) / (1 + lambda));
    CHECK(speeds[0] / 0.01 == doctest::Approx(expected).epsilon(0.01));
    for (int k = 1; k < 5; ++k) CHECK(speeds[k] / speeds[k - 1] == doctest::Approx(expected).epsilon(0.01));
  }
}

TEST_CASE("local damping refuses a coefficient outside [0, 1)") {
  dem::Soil<contact::LinearSpringDashpot, none, integrate::LocalDamping<>, search::BruteForce> soil;
  soil.law = {.normal_stiffness_npm = 1e5};
  soil.integrator.coefficient = 1.0;
  soil.particles.add(Vec3::Zero(), 0.01, 2500);
  soil.time_step.time_step_s = 1e-6;
  CHECK_THROWS_WITH_AS(soil.prepare(), "local_damping.coefficient = 1 is invalid; allowed: [0, 1)", input_error);
}
}  // namespace local_damping_test
