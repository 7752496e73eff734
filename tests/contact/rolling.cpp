// Sliding and rolling of a sphere on a plane (REFERENCES.md, "Sliding and rolling").
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

namespace rolling_test {
using namespace pipedem;

constexpr double r = 0.01, rho = 2500, g = 9.81;

template <class SoilT>
void place_on_floor(SoilT& soil, double kn, const Vec3& v, const Vec3& w) {
  const double m = rho * 4.0 / 3.0 * pi * r * r * r;
  soil.particles.add(Vec3(0, 0, r - m * g / kn), r, rho, v);  // at its resting overlap
  soil.particles.spin_radps.col(0) = w;
  soil.walls.push_back(walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ()));
  soil.gravity_mps2 = Vec3(0, 0, -g);
  soil.warn = [](const std::string&) {};
}

TEST_CASE("a sphere launched sliding rolls from t = 2 v0 / (7 mu g) at 5/7 of its speed") {
  const double kn = 1e6, mu = 0.3, v0 = 1.0;
  dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce> soil;
  soil.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 2.0 / 7.0 * kn,
              .normal_damping_nspm = 5.0, .tangential_damping_nspm = 1.0, .friction_coefficient = mu};
  place_on_floor(soil, kn, Vec3(v0, 0, 0), Vec3::Zero());
  soil.time_step.time_step_s = 1e-6;
  const double t_roll = 2 * v0 / (7 * mu * g);
  auto slip = [&] { return soil.particles.velocity_mps(0, 0) - r * soil.particles.spin_radps(1, 0); };
  double t_found = -1, s_prev = slip(), t_prev = 0;
  while (soil.time_s() < 1.5 * t_roll) {
    soil.step();
    const double s = slip();
    if (t_found < 0 && s <= 0) t_found = t_prev + (soil.time_s() - t_prev) * s_prev / (s_prev - s);
    s_prev = s;
    t_prev = soil.time_s();
  }
  CHECK(t_found == doctest::Approx(t_roll).epsilon(0.01));
  CHECK(soil.particles.velocity_mps(0, 0) == doctest::Approx(5.0 / 7.0 * v0).epsilon(0.01));
}

// Rolling at v0 without slip under a resisting moment M_r: the kinetic energy 0.7 m v0^2
// (translation plus rotation of a solid sphere) equals M_r times the rolled angle s / r.
template <class SoilT>
double stopping_distance(SoilT& soil, double kn, double v0) {
  place_on_floor(soil, kn, Vec3(v0, 0, 0), Vec3(0, v0 / r, 0));
  soil.time_step.time_step_s = 1e-5;
  double x_prev = 0, v_prev = v0;
  for (int k = 0; k < 1000000; ++k) {
    soil.step();
    const double v = soil.particles.velocity_mps(0, 0), x = soil.particles.position_m(0, 0);
    if (v <= 0) return x_prev + (x - x_prev) * v_prev / (v_prev - v);
    x_prev = x;
    v_prev = v;
  }
  return -1;
}

TEST_CASE("rolling resistance stops a rolling sphere at the distance the energy balance gives") {
  const double kn = 1e5, v0 = 0.1, eta = 0.1;
  const double expected = 0.7 * v0 * v0 / (eta * g);  // 0.7 m v0^2 r / (eta m g r)
  SUBCASE("Yade form, M_max = eta_r F_n r") {
    dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::VelocityVerlet, search::BruteForce> soil;
    soil.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 0.5 * kn, .normal_damping_nspm = 1.0,
                .friction_coefficient = 0.5};
    soil.rolling = {.stiffness_coefficient = 1.0, .moment_coefficient = eta};
    CHECK(stopping_distance(soil, kn, v0) == doctest::Approx(expected).epsilon(0.01));
  }
  SUBCASE("Iwashita-Oda, M_max = alpha B F_n with B = r") {
    dem::Soil<contact::LinearSpringDashpot, contact::IwashitaOdaRolling, integrate::VelocityVerlet, search::BruteForce> soil;
    soil.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 0.5 * kn, .normal_damping_nspm = 1.0,
                .friction_coefficient = 0.5};
    soil.rolling = {.rolling_stiffness_nm_per_rad = 5.0, .coefficient = eta};
    CHECK(stopping_distance(soil, kn, v0) == doctest::Approx(expected).epsilon(0.01));
  }
}

}  // namespace rolling_test
