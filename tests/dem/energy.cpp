// The energy balance of dissipative runs (issue 7): each dissipation is summed from its own work
// (dashpots, sliders, local damping) and the stored energies are computed from the state, so the
// balance kinetic + elastic + potential + dissipated = initial + work in is a real check; the
// kinetic energy after an impact, the 5/7 rolling speed and a constant force's work are numbers
// from outside the code.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <sstream>

#include <pipedem/pipedem.hpp>
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace dem_energy_test {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
template <class Integrator = integrate::VelocityVerlet, class Rolling = none>
using Tracked = dem::Soil<Law, Rolling, Integrator, search::VerletCells, none, none, dem::TrackEnergy>;

constexpr double r = 0.01, density = 2500, kn = 1e4;
const double mass = density * 4.0 / 3.0 * pi * r * r * r;

struct Impact {
  double e0, kinetic, dashpot, friction, balance;
};
/// Two spheres meeting off-centre and sliding, at `fraction` of the estimated stable step; `mu` and
/// `ct` the slider's coefficient and the tangential dashpot (mu 10: the contact sticks throughout).
Impact oblique_impact(double fraction, double mu = 0.3, double ct = 0.2) {
  Tracked<> s;
  s.warn = [](const std::string&) {};
  s.gravity_mps2.setZero();
  s.time_step.recommended_fraction = fraction;
  const double m_eff = 0.5 * mass;
  s.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 2.0 / 7.0 * kn,
           .normal_damping_nspm = Law::damping_for_restitution(0.5, kn, m_eff), .tangential_damping_nspm = ct,
           .friction_coefficient = mu};
  s.particles.add(Vec3(-1.05 * r, 0.4 * r, 0), r, density, Vec3(0.5, 0.3, 0));
  s.particles.add(Vec3(1.05 * r, -0.4 * r, 0), r, density, Vec3(-0.5, -0.3, 0.1));
  s.particles.spin_radps.col(0) = Vec3(0, 0, 20);
  s.prepare();
  const double e0 = s.particles.kinetic_energy_j();
  CHECK(s.energy().initial_j == doctest::Approx(e0));
  bool touched = false;
  for (int k = 0; k < 200000 && !(touched && s.touching_pairs() == 0); ++k) {
    s.step();
    touched = touched || s.touching_pairs() > 0;
  }
  REQUIRE(touched);
  s.run(10);  // between impacts: nothing stored
  const auto e = s.energy();
  CHECK(e.elastic_j == 0.0);
  return {e0, s.particles.kinetic_energy_j(), e.dashpot_j, e.friction_j, e.balance_error_j()};
}

TEST_CASE("an oblique sliding impact: dashpot and slider work close the kinetic energy lost within 1 %, converging with the step") {
  const auto a = oblique_impact(0.2), b = oblique_impact(0.1);
  const double lost = a.e0 - a.kinetic;
  MESSAGE("kinetic " << a.kinetic / a.e0 << " of the initial; dashpots " << a.dashpot / a.e0 << ", slider " << a.friction / a.e0
                     << "; balance error " << a.balance / lost << " of the loss at 0.2 of the limit, " << b.balance / (b.e0 - b.kinetic) << " at 0.1");
  CHECK(a.dashpot > 0.1 * a.e0);
  CHECK(a.friction > 0.01 * a.e0);  // the slider did slip
  // the kinetic energy comes from the velocities, the dissipation from the forces' work
  CHECK(std::abs(a.balance) < 0.01 * lost);
  // it converges at the second order (first order gives 0.5): the contact sticks for two steps, then
  // slides, and the slider's account books the sticking spring's last half kick (SliderMemory;
  // without it, 0.82 % and 0.37 % of the loss at 0.2 and 0.1 of the limit: 0.45)
  CHECK(std::abs(b.balance) < 0.35 * std::abs(a.balance));
}

TEST_CASE("a contact that sticks through an impact and ends stuck: its spring's energy is accounted at the second order in dt") {
  // mu 10: the tangential spring never slides, and the contact ends (the normal force at zero) with
  // the spring stretched; the spring's energy is then given up, with the work its force did since
  // its last evaluation (without that, 7.0 % and 3.4 % of the loss at 0.2 and 0.1 of the limit)
  const auto a = oblique_impact(0.2, 10.0, 0.0), b = oblique_impact(0.1, 10.0, 0.0);
  const double lost = a.e0 - a.kinetic;
  MESSAGE("balance error " << a.balance / lost << " of the loss at 0.2 of the limit, " << b.balance / (b.e0 - b.kinetic) << " at 0.1; "
                           << "given up by the spring at the end " << a.friction / a.e0 << " of the initial");
  CHECK(a.friction > 0.01 * a.e0);  // the spring held energy when the contact ended
  CHECK(std::abs(a.balance) < 0.01 * lost);
  CHECK(std::abs(b.balance) < 0.35 * std::abs(a.balance));
}

TEST_CASE("a sphere launched without spin on a floor rolls at 5/7 of its speed; the slider dissipates 1/7 m v0^2") {
  // analytic (e.g. Goldstein): the friction impulse takes v from v0 to 5/7 v0 and the spin to v / r;
  // kinetic energy 5/7 of 1/2 m v0^2 remains, the slider took the rest
  Tracked<> s;
  s.warn = [](const std::string&) {};
  const double g = 9.81, v0 = 0.5;
  s.gravity_mps2 = Vec3(0, 0, -g);
  s.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 2.0 / 7.0 * kn,
           .normal_damping_nspm = Law::damping_for_restitution(0.3, kn, mass), .friction_coefficient = 0.2};
  s.walls = {walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ())};
  s.particles.add(Vec3(0, 0, r - mass * g / kn), r, density, Vec3(v0, 0, 0));  // resting overlap: no bounce
  s.prepare();
  // sliding lasts 2 v0 / (7 mu g) = 0.073 s
  while (s.time_s() < 0.2) s.step();
  const auto e = s.energy();
  const double ke0 = 0.5 * mass * v0 * v0;
  MESSAGE("v / v0 " << s.particles.velocity_mps(0, 0) / v0 << ", spin r / v " << s.particles.spin_radps(1, 0) * r / s.particles.velocity_mps(0, 0)
                    << "; slider " << e.friction_j / ke0 << " of 1/2 m v0^2 (analytic 2/7), dashpots " << e.dashpot_j / ke0
                    << ", balance error " << e.balance_error_j() / ke0);
  CHECK(s.particles.velocity_mps(0, 0) == doctest::Approx(5.0 / 7.0 * v0).epsilon(0.01));
  CHECK(e.friction_j == doctest::Approx(2.0 / 7.0 * ke0).epsilon(0.01));
  CHECK(std::abs(e.balance_error_j()) < 1e-3 * ke0);
}

/// A sphere rolling without slip on a floor, slowed by Iwashita-Oda rolling resistance at its cap
/// (the rolling slider) until it stops and the rolling spring holds it: the balance error at the
/// end, over the kinetic energy it had, at `fraction` of the stable step.
double rolling_stop_balance(double fraction) {
  Tracked<integrate::VelocityVerlet, contact::IwashitaOdaRolling> s;
  s.warn = [](const std::string&) {};
  const double g = 9.81, v0 = 0.2;
  s.gravity_mps2 = Vec3(0, 0, -g);
  s.time_step.recommended_fraction = fraction;
  s.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 2.0 / 7.0 * kn,
           .normal_damping_nspm = Law::damping_for_restitution(0.3, kn, mass), .friction_coefficient = 0.5};
  s.rolling.rolling_stiffness_nm_per_rad = 1e-2;
  s.rolling.rolling_damping_nms_per_rad = 1e-6;
  s.rolling.coefficient = 0.1;
  s.walls = {walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ())};
  s.particles.add(Vec3(0, 0, r - mass * g / kn), r, density, Vec3(v0, 0, 0));  // resting overlap: no bounce
  s.particles.spin_radps.col(0) = Vec3(0, v0 / r, 0);
  s.prepare();
  // the cap 0.1 r m g stops it in 1.4 m r v0 / (0.1 r m g) = 0.29 s
  // (then it rocks on the rolling spring, at 4 % of v0)
  while (s.time_s() < 0.5) s.step();
  const auto e = s.energy();
  const double ke0 = 0.5 * mass * v0 * v0 + 0.5 * 0.4 * mass * r * r * (v0 / r) * (v0 / r);
  CHECK(e.rolling_j > 0.95 * ke0);  // the rolling slider took it
  CHECK(e.kinetic_j < 0.01 * ke0);
  return e.balance_error_j() / ke0;
}

TEST_CASE("a sphere stopped by rolling resistance: the rolling slider's account converges at the second order in dt") {
  // the change from the rolling slider to the rolling spring holding it (contact::SliderMemory; without
  // it -1.1e-4 and -5.6e-5 of the kinetic energy at 0.2 and 0.1 of the limit: first order)
  const double a = rolling_stop_balance(0.2), b = rolling_stop_balance(0.1);
  MESSAGE("balance error " << a << " of the kinetic energy at 0.2 of the limit, " << b << " at 0.1");
  CHECK(std::abs(a) < 1e-3);
  CHECK(std::abs(b) < 0.35 * std::abs(a));
}

TEST_CASE("a constant force's work on a free sphere: the external work equals F . displacement") {
  Tracked<> s;
  s.warn = [](const std::string&) {};
  s.gravity_mps2.setZero();
  s.law.normal_stiffness_npm = kn;
  s.particles.add(Vec3::Zero(), r, density, Vec3(0.1, 0, 0));
  const Vec3 f(0.02, -0.01, 0.005);
  const auto push = [&](dem::ParticleSet& p) { p.force_n.col(0) += f; };
  s.prepare(push);
  const Vec3 x0 = s.particles.position_m.col(0);
  for (int k = 0; k < 1000; ++k) s.step(push);
  const auto e = s.energy();
  const double work = f.dot(s.particles.position_m.col(0) - x0);
  CHECK(e.external_work_j == doctest::Approx(work).epsilon(1e-9));
  CHECK(e.kinetic_j - e.initial_j == doctest::Approx(work).epsilon(1e-9));
}

/// Spheres in a box with a lid at the top, rained and left to settle.
template <class S>
S box_of_grains(int n, unsigned seed) {
  S s;
  s.warn = [](const std::string&) {};
  s.gravity_mps2 = Vec3(0, 0, -9.81);
  s.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 0.5 * kn,
           .normal_damping_nspm = Law::damping_for_restitution(0.5, kn, 0.5 * mass), .tangential_damping_nspm = 0.05,
           .friction_coefficient = 0.5};
  const double side = 0.1;
  s.walls = walls::box(Vec3::Zero(), Vec3(side, side, 0.4), 0b111111);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = 2.2 * r;
  for (int k = 0; k < n; ++k) {
    const int per = static_cast<int>(side / a);
    const Vec3 x(a * (k % per + 0.5), a * ((k / per) % per + 0.5), a * (k / (per * per) + 0.5));
    s.particles.add(x + 0.1 * r * Vec3(u(rng), u(rng), u(rng)), r * (0.8 + 0.2 * u(rng)), density,
                    Vec3(0.2 * u(rng) - 0.1, 0.2 * u(rng) - 0.1, 0));
  }
  return s;
}

/// Worst |balance error| over the run, relative to the energy dissipated by then (potential zero at the floor).
template <class S>
double worst_balance(S& s, double t_end, double* dissipated_out = nullptr) {
  s.prepare();
  double worst = 0;
  while (s.time_s() < t_end) {
    for (int k = 0; k < 50; ++k) s.step();
    const auto e = s.energy();
    if (e.dissipated_j() > 1e-3 * e.initial_j) worst = std::max(worst, std::abs(e.balance_error_j()) / e.dissipated_j());
  }
  if (dissipated_out) *dissipated_out = s.energy().dissipated_j();
  return worst;
}

TEST_CASE("grains settling with local damping and rolling resistance: every dissipation summed, the balance within 1 %") {
  using S = Tracked<integrate::LocalDamping<>, contact::IwashitaOdaRolling>;
  auto s = box_of_grains<S>(125, 3);
  s.integrator.coefficient = 0.2;
  s.rolling.rolling_stiffness_nm_per_rad = 1e-2;
  s.rolling.rolling_damping_nms_per_rad = 1e-6;
  s.rolling.coefficient = 0.1;
  const double worst = worst_balance(s, 0.4);
  const auto e = s.energy();
  MESSAGE("dashpots " << e.dashpot_j << " J, sliders " << e.friction_j << ", rolling " << e.rolling_j << ", damping " << e.damping_j
                      << "; worst balance error " << worst << " of the dissipated");
  CHECK(e.dashpot_j > 0);
  CHECK(e.friction_j > 0);
  CHECK(e.rolling_j > 0);
  CHECK(e.damping_j > 0.05 * e.dissipated_j());
  CHECK(worst < 0.01);
}

TEST_CASE("a lid pressed into the grains: its work goes in, the balance closes within 1 %") {
  auto s = box_of_grains<Tracked<>>(100, 4);
  s.prepare();
  while (s.time_s() < 0.3) s.step();  // settled enough
  // lowest lid: replace the top wall by one moving down at 5 cm/s from above the grains
  double top = 0;
  for (index_t i = 0; i < s.particles.size(); ++i) top = std::max(top, s.particles.position_m(2, i) + s.particles.radius_m[i]);
  s.walls.back().point_m = Vec3(0.05, 0.05, top + 0.002);
  s.walls.back().velocity_mps = Vec3(0, 0, -0.05);
  s.particles_changed();
  double worst = 0;
  s.prepare();
  const double t0 = s.time_s();
  while (s.time_s() < t0 + 0.1) {
    for (int k = 0; k < 50; ++k) s.step();
    const auto e = s.energy();
    if (e.work_in_j() > 0) worst = std::max(worst, std::abs(e.balance_error_j()) / std::max(e.work_in_j(), e.dissipated_j()));
  }
  const auto e = s.energy();
  MESSAGE("lid work " << e.wall_work_j << " J, dissipated " << e.dissipated_j() << ", worst balance error " << worst);
  CHECK(e.wall_work_j > 0);
  CHECK(worst < 0.01);
}

TEST_CASE("the account does not depend on the thread count") {
  auto a = box_of_grains<Tracked<>>(100, 5);
  auto b = a;
  worst_balance(a, 0.05);
#if defined(_OPENMP)
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  worst_balance(b, 0.05);
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#endif
  CHECK(a.energy().dissipated_j() == b.energy().dissipated_j());
  CHECK(a.energy().elastic_j == b.energy().elastic_j);
}

TEST_CASE("a soil restored from its state goes on with the same account, bit for bit") {
  auto a = box_of_grains<Tracked<integrate::LocalDamping<>>>(100, 6);
  a.integrator.coefficient = 0.1;
  a.prepare();
  a.run(300);
  std::stringstream saved;
  io::StateWriter writer(saved);
  writer(a);
  auto b = box_of_grains<Tracked<integrate::LocalDamping<>>>(100, 6);  // the same scene, prepared, then restored
  b.integrator.coefficient = 0.1;
  b.prepare();
  io::StateReader reader(saved, "state");
  reader(b);
  a.run(300);
  b.run(300);
  CHECK(a.energy().dissipated_j() == b.energy().dissipated_j());
  CHECK(a.energy().damping_j == b.energy().damping_j);
  CHECK(a.energy().balance_error_j() == b.energy().balance_error_j());
}
}  // namespace dem_energy_test
