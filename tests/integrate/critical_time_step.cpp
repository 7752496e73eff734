// The stable-step estimate against the analytic limits of single contacts (REFERENCES.md, Time
// steps): within 10 %, a run at 0.9 of the analytic limit stays bounded, a run at 1.2x diverges.
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

namespace dt_test {
using namespace pipedem;

constexpr double r = 0.01, rho = 2500, g = 9.81, kn = 1e5;
const double m = rho * 4.0 / 3.0 * pi * r * r * r, inertia = 0.4 * m * r * r;

/// Largest |component| of the watched quantity over the run, relative to its start; a thrown
/// instability_error counts as divergence.
template <class SoilT, class Watch>
double growth(SoilT soil, double dt, int steps, Watch watch) {
  soil.time_step.time_step_s = dt;
  soil.time_step.force = true;  // run above the estimate on purpose
  soil.warn = [](const std::string&) {};
  soil.prepare();
  const double start = std::abs(watch(soil));
  double peak = start;
  try {
    for (int k = 0; k < steps; ++k) {
      soil.step();
      peak = std::max(peak, std::abs(watch(soil)));
      if (!(peak < 1e12 * start)) break;
    }
  } catch (const instability_error&) {
    return std::numeric_limits<double>::infinity();
  }
  return peak / start;
}

template <class SoilT>
void on_floor(SoilT& soil, const Vec3& v, const Vec3& w) {
  soil.particles.add(Vec3(0, 0, r - m * g / kn), r, rho, v);
  soil.particles.spin_radps.col(0) = w;
  soil.walls.push_back(walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ()));
  soil.gravity_mps2 = Vec3(0, 0, -g);
}

template <class SoilT>
double estimate(SoilT soil) {
  soil.time_step.time_step_s = 1e-9;
  soil.prepare();
  return soil.current_time_step_limit_s();
}

template <class SoilT, class Watch>
void check_mode(const SoilT& soil, double analytic, Watch watch) {
  CHECK(estimate(soil) == doctest::Approx(analytic).epsilon(0.10));
  CHECK(estimate(soil) <= analytic * 1.0000001);  // never optimistic
  CHECK(growth(soil, 0.9 * analytic, 4000, watch) < 10.0);
  CHECK(growth(soil, 1.2 * analytic, 4000, watch) > 1e3);
}

using Linear = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce>;

TEST_CASE("normal mode, sphere on a wall: 2 sqrt(m / kn)") {
  Linear soil;
  soil.law = {.normal_stiffness_npm = kn, .friction_coefficient = 0.5};
  on_floor(soil, Vec3(0, 0, 1e-3), Vec3::Zero());
  check_mode(soil, 2 * std::sqrt(m / kn), [](const auto& s) { return s.particles.velocity_mps(2, 0); });
}

TEST_CASE("normal mode with damping: (2/omega)(sqrt(1 + zeta^2) - zeta)") {
  for (double zeta : {0.2, 0.5, 1.0}) {
    CAPTURE(zeta);
    Linear soil;
    soil.law = {.normal_stiffness_npm = kn, .normal_damping_nspm = 2 * zeta * std::sqrt(kn * m), .no_tension = false};
    on_floor(soil, Vec3(0, 0, 1e-3), Vec3::Zero());
    const double w = std::sqrt(kn / m);
    check_mode(soil, 2 / w * (std::sqrt(1 + zeta * zeta) - zeta),
               [](const auto& s) { return s.particles.velocity_mps(2, 0); });
  }
}

TEST_CASE("normal mode, a bonded pair of equal spheres: 2 sqrt(m* / kn), sqrt(2) faster than on a wall") {
  dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce, contact::CohesiveBond> soil;
  soil.law = {.normal_stiffness_npm = kn};
  soil.cohesion = {.normal_strength_pa = 1e30, .shear_strength_pa = 1e30, .bond_new_contacts = true};
  soil.gravity_mps2.setZero();
  soil.particles.add(Vec3(0, 0, 0), r, rho, Vec3(1e-3, 0, 0));
  soil.particles.add(Vec3(2 * r - 1e-7, 0, 0), r, rho);
  check_mode(soil, 2 * std::sqrt(m / 2 / kn), [](const auto& s) { return s.particles.velocity_mps(0, 0); });
}

TEST_CASE("tangential mode with rotation, sphere on a wall: 2 / sqrt(3.5 kt / m)") {
  Linear soil;
  soil.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = kn, .friction_coefficient = 1e6};
  on_floor(soil, Vec3(1e-3, 0, 0), Vec3::Zero());
  check_mode(soil, 2 / std::sqrt(3.5 * kn / m), [](const auto& s) { return s.particles.velocity_mps(0, 0); });
}

TEST_CASE("rolling mode, sphere on a wall: 2 sqrt(I / kr) (paper 001's rolling spring sets the step)") {
  dem::Soil<contact::LinearSpringDashpot, contact::IwashitaOdaRolling, integrate::VelocityVerlet, search::BruteForce> soil;
  soil.law = {.normal_stiffness_npm = kn, .friction_coefficient = 0.5};
  const double kr = 10.0;
  soil.rolling = {.rolling_stiffness_nm_per_rad = kr, .coefficient = 1e9};
  on_floor(soil, Vec3::Zero(), Vec3(0, 0.1, 0));
  check_mode(soil, 2 * std::sqrt(inertia / kr), [](const auto& s) { return s.particles.spin_radps(1, 0); });
}

TEST_CASE("the Gershgorin bound: n equal contacts of equal spheres give sqrt(2 m / sum k) (paper 004 eq. 12)") {
  std::vector<integrate::ContactModes> c(6);
  for (auto& x : c) {
    x.kn = kn;
    x.inv_mass_other = 1 / m;
  }
  const auto l = integrate::particle_limits(m, inertia, r, c);
  CHECK(l.normal_s == doctest::Approx(std::sqrt(2.0) * std::sqrt(m / (6 * kn))));
}

TEST_CASE("a step above the estimated limit is refused at set-up with input_error; above 0.2 of it warns") {
  Linear soil;
  soil.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = kn, .friction_coefficient = 0.5};
  on_floor(soil, Vec3::Zero(), Vec3::Zero());
  auto probe = soil;
  probe.time_step.time_step_s = 1e-9;
  probe.prepare();
  const double limit = probe.setup_time_step_limit_s();
  std::string warned;
  soil.warn = [&](const std::string& s) { warned = s; };
  soil.time_step.time_step_s = 1.01 * limit;
  CHECK_THROWS_AS(soil.prepare(), input_error);
  try {
    soil.prepare();
  } catch (const input_error& e) {
    CHECK(std::string(e.what()).find("time_step.time_step_s") != std::string::npos);
  }
  soil.time_step.time_step_s = 0.5 * limit;
  soil.prepare();
  CHECK(warned.find("recommended") != std::string::npos);
}
}  // namespace dt_test
