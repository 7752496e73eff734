// Cohesive bonds break at the strength they were given (the CohFrictPhys model, Smilauer et al. 2015).
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

namespace cohesion_test {
using namespace pipedem;
using Soil = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce,
                       contact::CohesiveBond>;

// Two spheres touching with a small overlap; the second is driven at a constant velocity.
double peak_force(Soil& soil, const Vec3& pull_velocity, int component, double& after) {
  const double r = 0.01;
  soil.particles.add(Vec3(0, 0, 0), r, 2500);
  soil.particles.add(Vec3(2 * r - 1e-6, 0, 0), r, 2500);
  soil.gravity_mps2.setZero();
  soil.time_step.time_step_s = 1e-6;
  soil.warn = [](const std::string&) {};
  soil.prepare();
  soil.bond_contacts();
  double peak = 0;
  for (int k = 0; k < 40000; ++k) {
    for (int p = 0; p < 2; ++p) {  // hold the first, drive the second
      soil.particles.velocity_mps.col(p) = p ? pull_velocity : Vec3::Zero();
      soil.particles.spin_radps.col(p).setZero();
    }
    soil.step();
    peak = std::max(peak, std::abs(soil.particles.force_n(component, 1)));
  }
  after = std::abs(soil.particles.force_n(component, 1));
  return peak;
}

TEST_CASE("a bond carries tension up to normal_strength r^2, then breaks") {
  Soil soil;
  soil.law = {.normal_stiffness_npm = 1e5, .tangential_stiffness_npm = 5e4, .friction_coefficient = 0.5};
  soil.cohesion = {.normal_strength_pa = 1e5, .shear_strength_pa = 1e9};
  double after = 0;
  const double peak = peak_force(soil, Vec3(5e-3, 0, 0), 0, after);
  CHECK(peak == doctest::Approx(1e5 * 1e-4).epsilon(0.002));  // 10 N
  CHECK(after == 0.0);
}

TEST_CASE("a bond carries shear up to shear_strength r^2 plus friction, then slides by friction only") {
  Soil soil;
  // no normal load: the Coulomb part is mu * max(F_n, 0) = 0 once the overlap is tiny
  soil.law = {.normal_stiffness_npm = 1e5, .tangential_stiffness_npm = 5e4, .friction_coefficient = 0.0};
  soil.cohesion = {.normal_strength_pa = 1e9, .shear_strength_pa = 2e4};
  double after = 0;
  const double peak = peak_force(soil, Vec3(0, 5e-3, 0), 1, after);
  CHECK(peak == doctest::Approx(2e4 * 1e-4).epsilon(0.002));  // 2 N
  CHECK(after == 0.0);
}

}  // namespace cohesion_test
