// Cundall-Strack with stiffness from modulus and radius (paper 004, eqs. 2-7): for two spheres of
// radii r_A, r_B and one modulus E, K_N = 2E r_A r_B / (r_A + r_B); the undamped contact lasts
// pi sqrt(m* / K_N) and returns the speed it took.
#include <doctest/doctest.h>

#include "../support/collision.hpp"

namespace cundall_strack_test {
using namespace pipedem;

TEST_CASE("Cundall-Strack: K_N from E and r, duration pi sqrt(m*/K_N), elastic rebound") {
  const double e_mod = 1e7, r = 0.005, m = 2500 * 4.0 / 3.0 * pi * r * r * r;
  dem::Soil<contact::CundallStrack, none, integrate::VelocityVerlet, search::BruteForce> soil;
  soil.law = {.young_modulus_pa = e_mod, .stiffness_ratio = 0.3, .friction_angle_deg = 26.565};
  const double kn = e_mod * r;  // equal radii: 2E r r / (2r); 5e4 N/m as the peers' README says
  CHECK(kn == doctest::Approx(5e4));
  const double t_c = pi * std::sqrt(m / 2 / kn);
  const auto res = test::collide(soil, r, m, 0.5, t_c / 200, 0.4, false, [kn](double ov, double) { return kn * ov; });
  CHECK(res.duration_s == doctest::Approx(t_c).epsilon(0.005));
  CHECK(res.restitution == doctest::Approx(1.0).epsilon(1e-4));
  CHECK(res.max_overlap_m == doctest::Approx(0.5 * std::sqrt(m / 2 / kn)).epsilon(0.005));  // v sqrt(m*/k)
}

TEST_CASE("Cundall-Strack: unequal radii and a wall") {
  contact::CundallStrack law{.young_modulus_pa = 2e8, .stiffness_ratio = 0.5, .friction_angle_deg = 30};
  law.prepare();
  contact::ContactPoint c{Vec3::UnitZ(), 1e-5, Vec3::Zero(), Vec3::Zero(), 0.01, 0.03, 1.0, 1.0};
  const auto k = law.coefficients(c);
  CHECK(k.kn == doctest::Approx(2 * 2e8 * 0.01 * 2 * 2e8 * 0.03 / (2 * 2e8 * 0.01 + 2 * 2e8 * 0.03)));
  CHECK(k.kt == doctest::Approx(0.5 * k.kn));
  CHECK(k.mu == doctest::Approx(std::tan(pi / 6)));
  c.radius_j_m = std::numeric_limits<double>::infinity();
  CHECK(law.coefficients(c).kn == doctest::Approx(2 * 2e8 * 0.01));  // the limit r_B -> inf
}

TEST_CASE("Hertz: the set-up step limit is the Rayleigh time pi R sqrt(rho/G) / (0.1631 nu + 0.8766)") {
  dem::Soil<contact::HertzMindlin, none, integrate::VelocityVerlet, search::BruteForce> soil;
  soil.law = {.young_modulus_pa = 4.8e10, .poisson_ratio = 0.2, .restitution = 0.9};
  soil.particles.add(Vec3::Zero(), 0.01, 2800);
  soil.particles.add(Vec3(0.1, 0, 0), 0.005, 2800);
  soil.time_step.time_step_s = 1e-9;
  soil.prepare();
  const double g = 4.8e10 / (2 * 1.2);
  const double t_r = pi * 0.005 * std::sqrt(2800 / g) / (0.1631 * 0.2 + 0.8766);  // the smaller sphere rules
  CHECK(soil.setup_time_step_limit_s() == doctest::Approx(t_r));
  CHECK(t_r == doctest::Approx(6.4e-6).epsilon(0.01));
}
}  // namespace cundall_strack_test
