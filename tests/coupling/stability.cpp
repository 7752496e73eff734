// Stiffness contrasts of the papers: grains falling onto a pipe stay bounded at the estimated step.
// Paper 000: a steel pipe (2e11 Pa) under grains with kn = 1.59e6 N/m; paper 001: kn = 1e2 N/m with
// a rolling spring of 30 N m/rad that sets the step, its pipe modulus as printed (1e4 Pa, extreme)
// and as REFERENCES.md suggests (1e7 Pa). Each runs with the energy account (dem::TrackEnergy): at
// 0.2 of the stable step the whole scene's balance closes within 1 % of the energy that went
// through it (dissipation summed from the dashpots', sliders' and damping's work on both sides of
// every contact, the pipe's from its own forces), checked at the end of every pipe step once a
// tenth of the run's dissipation has happened; at 0.9 it stays bounded and holds no more than 1.1
// times the initial energy plus the work put in.
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>
#include <random>

namespace stability_test {
using namespace pipedem;
using beam::EulerBernoulli;
using beam::LinearElastic;
using Law = contact::LinearSpringDashpot;

template <class Soil>
void rain(Soil& soil, int n, double r_min, double r_max, double density, const Vec3& lo, const Vec3& hi, unsigned seed,
          const Vec3& velocity = Vec3::Zero()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double a = 2.05 * r_max;
  const int nx = static_cast<int>((hi.x() - lo.x()) / a), ny = static_cast<int>((hi.y() - lo.y()) / a);
  for (int k = 0; k < n; ++k) {
    const int ix = k % nx, iy = (k / nx) % ny, iz = k / (nx * ny);
    soil.particles.add(Vec3(lo.x() + a * (ix + 0.5), lo.y() + a * (iy + 0.5), lo.z() + a * (iz + 0.5)), r_min + (r_max - r_min) * u(rng), density, velocity);
  }
}

/// The energy account watched over a run, at the end of pipe steps.
struct EnergyWatch {
  struct Sample {
    double error_j, scale_j;
  };
  std::vector<Sample> samples;
  double worst_excess = -1.0;  ///< the largest (stored - initial - work in) / (initial + work in)
  CoupledEnergy last;

  template <class Sim>
  void operator()(const Sim& s) {
    if (s.soil.step_count() % static_cast<std::size_t>(s.beam_every()) != 0) return;  // the account is exact there
    last = s.energy();
    const double in = last.initial_j() + last.work_in_j();
    samples.push_back({last.balance_error_j(), std::max(last.dissipated_j(), last.work_in_j())});
    worst_excess = std::max(worst_excess, (last.stored_j() - in) / in);
  }
  /// The largest |error| / scale once the scale passed a tenth of its final value.
  double worst_error() const {
    double worst = 0.0;
    for (const auto& x : samples)
      if (x.scale_j > 0.1 * samples.back().scale_j) worst = std::max(worst, std::abs(x.error_j) / x.scale_j);
    return worst;
  }
  /// Observe about 50 times over a run of `duration_s`, at whole pipe steps.
  template <class Sim>
  static std::size_t every(const Sim& sim, double duration_s) {
    const auto b = static_cast<std::size_t>(sim.beam_every());
    const auto at_least = std::max<std::size_t>(1, static_cast<std::size_t>(duration_s / sim.soil.dt_s() / 50.0));
    return b * ((at_least + b - 1) / b);
  }
};

/// At 0.2 of the limit the balance closes within `tolerance` (1 %); at 0.9 the stored energy stays
/// below 1.1 x (initial + work in).
void check_energy(const EnergyWatch& w, double fraction, double tolerance = 0.01) {
  const auto& e = w.last;
  MESSAGE("at " << fraction << " of the limit: balance error " << w.worst_error() << " of the energy through (dissipated "
                << e.dissipated_j() << " J: soil " << e.soil.dissipated_j() << ", pipe damping " << e.pipe.damping_j
                << ", pipe contacts " << e.pipe_contacts_dissipated_j() << " (dashpots " << e.pipe_contacts_dashpot_j << ", sliders "
                << e.pipe_contacts_friction_j << ", rolling " << e.pipe_contacts_rolling_j << "); work in " << e.work_in_j()
                << " J); errors: soil " << e.soil.balance_error_j() << ", pipe " << e.pipe.balance_error_j() << ", coupling "
                << e.coupling_error_j() << " J; largest excess over initial + work in " << w.worst_excess);
  REQUIRE(w.samples.size() > 10);
  CHECK(e.dissipated_j() > 0.0);
  CHECK(e.pipe_contacts_dissipated_j() > 0.0);
  if (fraction <= 0.2) CHECK(w.worst_error() < tolerance);
  CHECK(w.worst_excess < 0.1);
}

template <class Sim>
void check_bounded(const Sim& sim, double max_speed_mps, double max_pipe_m) {
  const auto& p = sim.soil.particles;
  CHECK(p.position_m.allFinite());
  CHECK(p.velocity_mps.colwise().norm().maxCoeff() < max_speed_mps);
  CHECK(sim.pipe().displacements().allFinite());
  double pipe = 0;
  for (index_t k = 0; k < sim.pipe().model().nodes(); ++k) pipe = std::max(pipe, sim.pipe().displacements().template segment<3>(6 * k).norm());
  CAPTURE(pipe);
  CHECK(pipe < max_pipe_m);
}

using Tracked = dem::TrackEnergy;

void paper000(double fraction) {
  using Soil = dem::Soil<Law, contact::IwashitaOdaRolling, integrate::VelocityVerlet, search::VerletCells, none, none, Tracked>;
  Soil soil;
  soil.warn = [](const std::string&) {};
  soil.time_step.recommended_fraction = fraction;
  soil.law.normal_stiffness_npm = 1.59e6;
  soil.law.tangential_stiffness_npm = 4.53e5;
  soil.law.normal_damping_nspm = 853;
  soil.law.tangential_damping_nspm = 456;
  soil.law.friction_coefficient = 0.5;
  soil.rolling.rolling_stiffness_nm_per_rad = 0.0;
  soil.rolling.coefficient = 0.5;  // paper 000's rolling constant, as the slider's coefficient
  const Vec3 lo(0, -0.2, -0.15), hi(0.72, 0.2, 0.6);
  rain(soil, 240, 0.01, 0.03, 2650, Vec3(0, -0.2, 0.09), Vec3(0.72, 0.2, 0.6), 7, Vec3(0, 0, -0.5));
  soil.walls = walls::box(lo, hi, 0b011111);
  using P = beam::Pipe<EulerBernoulli, beam::BilinearSteel, beam::SmallDisplacement, beam::Newmark>;
  auto m = beam::Model::straight(Vec3(0, 0, 0), Vec3(0.72, 0, 0), 6, beam::AnnularSection::from_diameters(0.1778, 0.1690),
                                 LinearElastic{2e11, 0.3, 7850});
  Simulator<Soil, P, none> sim(soil);
  sim.set_soil_box(lo, hi);
  PipeSetup<P, Law, contact::IwashitaOdaRolling> setup{m, beam::BilinearSteel{}, beam::Newmark{0.5, 0.25, 1.631, 0.1083e-3},
                                                       {PipeEnd::fixed, PipeEnd::fixed}, soil.law, soil.rolling};
  sim.set_pipe(setup);
  sim.prepare();
  CAPTURE(sim.soil.dt_s());
  CAPTURE(sim.beam_every());
  std::size_t most = 0;
  EnergyWatch watch;
  sim.run_until(0.02, [&](const auto& sm) {
    most = std::max(most, sm.pipe_contacts().touching());
    watch(sm);
  }, EnergyWatch::every(sim, 0.02));

  check_bounded(sim, 5.0, 1e-3);
  CHECK(most > 0);  // grains did hit the pipe
  check_energy(watch, fraction);
}

TEST_CASE("paper 000's contrast: steel pipe under grains with kn = 1.59e6 N/m" * doctest::test_suite("slow")) {
  for (const double fraction : {0.2, 0.9}) paper000(fraction);
}

template <class Pipe>
/// Returns the worst balance error over the energy that went through (EnergyWatch).
double paper001(double pipe_modulus_pa, double max_pipe_m, double fraction, int elements = 8, double tolerance = 0.01, int beam_every = 0) {
  using Soil = dem::Soil<Law, contact::IwashitaOdaRolling, integrate::VelocityVerlet, search::VerletCells, none, none, Tracked>;
  Soil soil;
  soil.warn = [](const std::string&) {};
  soil.time_step.recommended_fraction = fraction;
  soil.law.normal_stiffness_npm = 1e2;
  soil.law.tangential_stiffness_npm = 3e1;
  soil.law.normal_damping_nspm = 0.30;
  soil.law.tangential_damping_nspm = 0.17;
  soil.law.friction_coefficient = 0.5;
  soil.rolling.rolling_stiffness_nm_per_rad = 30.0;  // paper 001 table 1: it sets the time step
  soil.rolling.coefficient = 0.1;                     // alpha not given (REFERENCES.md)
  const Vec3 lo(0, -0.05, -0.04), hi(0.2, 0.05, 0.12);
  rain(soil, 300, 0.005, 0.005, 2500, Vec3(0, -0.05, 0.03), Vec3(0.2, 0.05, 0.12), 11);
  soil.walls = walls::box(lo, hi, 0b011111);
  // pipe: D 5 cm; wall thickness and density not given: 5 mm and 1000 kg/m^3
  auto m = beam::Model::straight(Vec3(0, 0, 0), Vec3(0.2, 0, 0), elements, beam::AnnularSection::from_diameters(0.05, 0.04),
                                 LinearElastic{pipe_modulus_pa, 0.3, 1000});
  Simulator<Soil, Pipe, none> sim(soil);
  PipeSetup<Pipe, Law, contact::IwashitaOdaRolling> setup{m, LinearElastic{pipe_modulus_pa, 0.3, 1000},
                                                          beam::Newmark{0.5, 0.25, 0.0, 1e-3}, {PipeEnd::fixed, PipeEnd::fixed},
                                                          soil.law, soil.rolling};
  setup.beam_every = beam_every;
  sim.set_pipe(setup);
  sim.prepare();
  const double rolling_limit = 2.0 / std::sqrt(30.0 / sim.soil.particles.inertia_kgm2[0]);
  CAPTURE(sim.soil.dt_s());
  CAPTURE(rolling_limit);
  CAPTURE(sim.beam_every());
  CHECK(sim.soil.setup_time_step_limit_s() < 1.5 * rolling_limit);  // the rolling spring sets it
  std::size_t most = 0;
  EnergyWatch watch;
  sim.run_until(0.08, [&](const auto& sm) {
    most = std::max(most, sm.pipe_contacts().touching());
    watch(sm);
  }, EnergyWatch::every(sim, 0.08));
  check_bounded(sim, 2.0, max_pipe_m);
  CHECK(most > 0);
  check_energy(watch, fraction, tolerance);
  return watch.worst_error();
}

TEST_CASE("paper 001's contrast: kn = 1e2 N/m, rolling spring 30 N m/rad, pipe at 1e7 Pa" * doctest::test_suite("slow")) {
  for (const double fraction : {0.2, 0.9})
    paper001<beam::Pipe<EulerBernoulli, LinearElastic, beam::SmallDisplacement, beam::Newmark>>(1e7, 0.005, fraction);
}
TEST_CASE("paper 001's extreme soft pipe at 1e4 Pa (as printed), corotational" * doctest::test_suite("slow")) {
  // The pipe sags like a string, and the subcycling costs energy here: the pipe answers its loads
  // a pipe step late while it moves fast. Measured: 0.61 % at the chosen ratio (a pipe step every
  // 97 DEM steps: a fiftieth of a node's period on its contact springs), 0.39 % every 10, 0.37 %
  // every step; 1.6 % at a tenth of that period (489), the ratio chosen before.
  using P = beam::Pipe<EulerBernoulli, LinearElastic, beam::Corotational, beam::Newmark>;
  for (const double fraction : {0.2, 0.9}) {
    const double chosen = paper001<P>(1e4, 0.1, fraction, 8);
    const double every10 = paper001<P>(1e4, 0.1, fraction, 8, 0.01, 10);
    CHECK(every10 < chosen);
  }
}
TEST_CASE("a steel pipe (2e11 Pa) in paper 001's soft soil (kn = 1e2 N/m)" * doctest::test_suite("slow")) {
  // the largest stiffness contrast of issue 7's list: the pipe is 1e9 times stiffer than a contact
  // per unit length, so it hardly moves; what must hold is the grains' step
  for (const double fraction : {0.2, 0.9})
    paper001<beam::Pipe<EulerBernoulli, LinearElastic, beam::SmallDisplacement, beam::Newmark>>(2e11, 1e-4, fraction);
}

void reverse_offset(double fraction) {
  using S = dem::Soil<Law, none, integrate::LocalDamping<>, search::VerletCells, none, none, Tracked>;
  using P = beam::Pipe<EulerBernoulli, beam::BilinearSteel, beam::Corotational, beam::Newmark>;
  const double r = 0.005, d = 0.02, lx = 0.3, ly = 0.06, lz = 0.1, offset = 1.5 * d;
  S soil;
  soil.warn = [](const std::string&) {};
  soil.time_step.recommended_fraction = fraction;
  soil.time_step.assumed_contacts = 8.0;  // the sheared lattice reaches ~7 (at 0.9 of a 6-contact estimate the check at rebuild stops it)
  soil.law = {.normal_stiffness_npm = 1e4, .tangential_stiffness_npm = 5e3, .normal_damping_nspm = 0.05, .friction_coefficient = 0.5};
  soil.integrator.coefficient = 0.2;
  const double a = 2.0 * r * 1.001;
  for (int i = 0; i < static_cast<int>(lx / a); ++i)
    for (int j = 0; j < static_cast<int>(ly / a); ++j)
      for (int k = 0; k < static_cast<int>(lz / a); ++k) {
        const Vec3 x(a * (i + 0.5), -0.5 * ly + a * (j + 0.5), a * (k + 0.5));
        if (std::hypot(x.y(), x.z() - 0.5 * lz) >= 0.5 * d + r) soil.particles.add(x, r, 2500);
      }
  Simulator<S, P, ground::DipSlip> sim(soil);
  const ground::DipSlip fault{0.5 * lx, 0.5 * lz, 45.0, ground::Sense::reverse, ground::Ramp{0.5, offset, 0.0}, ground::MovingBlock::plus_x};
  const Vec3 lo(0, -0.5 * ly, 0), hi(lx, 0.5 * ly, lz + 0.05);
  sim.set_ground(fault, lo, hi, 0b011111);
  const beam::BilinearSteel steel{.young_modulus_pa = 2e9, .tangent_modulus_pa = 2e7, .yield_tension_pa = 2e7, .yield_compression_pa = -2e7,
                                  .density_kgm3 = 2000};
  auto m = beam::Model::straight(Vec3(0, 0, 0.5 * lz), Vec3(lx, 0, 0.5 * lz), 12, beam::AnnularSection::from_diameters(d, d - 0.002),
                                 LinearElastic{steel.young_modulus_pa, 0.3, steel.density_kgm3});
  sim.set_pipe({m, steel, beam::Newmark{0.5, 0.25, 0.0, 1e-4}, {PipeEnd::fixed, PipeEnd::fixed}, soil.law});
  sim.prepare();
  CAPTURE(sim.beam_every());
  const auto n = sim.soil.particles.size();
  EnergyWatch watch;
  CHECK_NOTHROW(sim.run_until(fault.duration_s() + 1e-9, [&](const auto& sm) { watch(sm); }, EnergyWatch::every(sim, fault.duration_s())));
  CHECK(sim.ground_amount_m() == doctest::Approx(offset));
  const auto& p = sim.soil.particles;
  REQUIRE(p.size() == n);
  CHECK(p.position_m.allFinite());
  // inside the container, which the hanging wall has carried up and across by the offset (the top is open)
  const Vec3 slack(offset + r, 1e-9, offset + r);
  for (index_t i = 0; i < p.size(); ++i) {
    CHECK((p.position_m.col(i).array() >= (lo - slack).array()).all());
    CHECK((p.position_m.col(i).array() <= (hi + slack).array()).all());
  }
  // the pipe followed the ground: its hanging-wall end rose by offset sin(45 deg)
  const auto& u = sim.pipe().displacements();
  CHECK(u[beam::Model::dof(12, 2)] == doctest::Approx(offset * std::sin(pi / 4)).epsilon(1e-6));
  CHECK(u.allFinite());
  check_energy(watch, fraction);
}

TEST_CASE("a reverse fault offset of 1.5 pipe diameters: no instability, no grain out of the moving container" *
          doctest::test_suite("slow")) {
  for (const double fraction : {0.2, 0.9}) reverse_offset(fraction);
}
}  // namespace stability_test
