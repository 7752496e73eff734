// What a physics slot costs switched on, against `none`: the settle scene (n = 12, 3,456 spheres,
// settled for 6,000 steps first) continued for 200 steps per iteration with
//   bare       Soil<LinearSpringDashpot>                       (5 walls)
//   rolling    + YadeRolling with zero coefficients            (same physics, the code runs)
//   cohesion   + CohesiveBond with zero strengths              (same physics)
//   damping    LocalDamping<> with coefficient 0               (same physics)
//   periodic   + Periodic<0> over [-L/2, 3L/2), twice the box     (same physics: nothing meets across)
//   no_walls   bare without its walls                          (the cost of 5 walls)
//   energy     + dem::TrackEnergy                              (same physics, with its account)
//   simulator  Simulator<Soil<LinearSpringDashpot>, none, none> (no pipe, no ground: should be bare)
// and one coupled scene, the same grains with a pipe (2 cm, 8 Newmark elements, free ends) laid
// on their surface across the box, free to settle onto them:
//   pipe          Simulator<Soil, Pipe, none>          (the pipe's cost: contacts, loads, Newmark;
//                 the box as walls::box's finite rectangles, not the planes above)
//   pipe_ground   Simulator<Soil, Pipe, ground::Still> (the same rectangles from the ground's
//                 container; nothing moves, so the same physics: the ground slot's cost)
// Counter: ns per particle-step. A slot set to none should cost nothing beyond bare.
#include <benchmark/benchmark.h>

#include <pipedem/simulator.hpp>

#include "../examples/settle/settle_scene.hpp"

namespace {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;

const dem::ParticleSet& settled() {
  static const dem::ParticleSet p = [] {
    settle::Soil s;
    const double side = settle::make_lattice(s, 12);
    settle::configure(s, side);
    s.warn = [](const std::string&) {};
    s.run(6000);
    return s.particles;
  }();
  return p;
}

template <class S>
void run(benchmark::State& state, S soil, bool walls = true) {
  const double side = 2.2 * settle::radius_m * 12;
  settle::Soil reference;
  settle::configure(reference, side);
  soil.law = reference.law;
  soil.walls = walls ? reference.walls : std::vector<walls::Wall>{};
  soil.time_step.time_step_s = settle::time_step_s;
  soil.search.skin = reference.search.skin;
  soil.warn = [](const std::string&) {};
  soil.particles = settled();
  soil.prepare();
  for (auto _ : state) soil.run(200);
  state.counters["ns/particle-step"] = benchmark::Counter(
      200.0 * static_cast<double>(soil.particles.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_leave_out_bare(benchmark::State& s) { run(s, dem::Soil<Law>{}); }
void BM_leave_out_rolling(benchmark::State& s) {
  dem::Soil<Law, contact::YadeRolling> soil;
  soil.rolling = {.stiffness_coefficient = 0.0, .moment_coefficient = 0.0};
  run(s, soil);
}
void BM_leave_out_cohesion(benchmark::State& s) {
  run(s, dem::Soil<Law, none, integrate::VelocityVerlet, search::VerletCells, contact::CohesiveBond>{});
}
void BM_leave_out_damping(benchmark::State& s) {
  dem::Soil<Law, none, integrate::LocalDamping<>> soil;
  soil.integrator.coefficient = 0.0;
  run(s, soil);
}
void BM_leave_out_energy(benchmark::State& s) {
  run(s, dem::Soil<Law, none, integrate::VelocityVerlet, search::VerletCells, none, none, dem::TrackEnergy>{});
}
void BM_leave_out_periodic(benchmark::State& s) {
  dem::Soil<Law, none, integrate::VelocityVerlet, search::VerletCells, none, walls::Periodic<0>> soil;
  const double side = 2.2 * settle::radius_m * 12;
  soil.periodic = {-0.5 * side, 1.5 * side};
  run(s, soil);
}
void BM_leave_out_no_walls(benchmark::State& s) { run(s, dem::Soil<Law>{}, false); }
void BM_leave_out_simulator(benchmark::State& state) {
  const double side = 2.2 * settle::radius_m * 12;
  settle::Soil reference;
  settle::configure(reference, side);
  dem::Soil<Law> soil;
  soil.law = reference.law;
  soil.walls = reference.walls;
  soil.time_step.time_step_s = settle::time_step_s;
  soil.search.skin = reference.search.skin;
  soil.warn = [](const std::string&) {};
  soil.particles = settled();
  Simulator<dem::Soil<Law>, none, none> sim(soil);
  sim.prepare();
  for (auto _ : state)
    for (int k = 0; k < 200; ++k) sim.step();
  state.counters["ns/particle-step"] = benchmark::Counter(
      200.0 * static_cast<double>(sim.soil.particles.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

using CoupledPipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::SmallDisplacement, beam::Newmark>;

template <class Sim>
void run_coupled(benchmark::State& state, bool ground) {
  const double side = 2.2 * settle::radius_m * 12;
  settle::Soil reference;
  settle::configure(reference, side);
  dem::Soil<Law> soil;
  soil.law = reference.law;
  // the ground's container is walls::box's finite rectangles; the scene without ground gets the same
  const Vec3 box_hi(side, side, 2 * side);
  soil.walls = ground ? std::vector<walls::Wall>{} : walls::box(Vec3::Zero(), box_hi, 0b011111);
  soil.time_step.time_step_s = settle::time_step_s;
  soil.search.skin = reference.search.skin;
  soil.warn = [](const std::string&) {};
  soil.particles = settled();
  const double d = 0.02;
  double top = 0;  // the highest grain under the pipe
  for (index_t i = 0; i < soil.particles.size(); ++i)
    if (std::abs(soil.particles.position_m(1, i) - 0.5 * side) < 0.5 * d + settle::radius_m)
      top = std::max(top, soil.particles.position_m(2, i) + settle::radius_m);
  const beam::LinearElastic material{1e9, 0.4, 1000.0};  // a polymer pipe
  const double z = top + 0.5 * d;
  const auto model = beam::Model::straight(Vec3(0, 0.5 * side, z), Vec3(side, 0.5 * side, z), 8,
                                           beam::AnnularSection::from_diameters(d, d - 0.004), material);
  Sim sim(soil);
  if constexpr (Sim::has_ground) sim.set_ground(ground::Still{}, Vec3::Zero(), box_hi, 0b011111);
  else sim.set_soil_box(Vec3::Zero(), box_hi);
  sim.set_pipe({model, material, beam::Newmark{}, {PipeEnd::free, PipeEnd::free}, reference.law});
  sim.prepare();
  for (int k = 0; k < 2000; ++k) sim.step();  // the pipe settles onto the grains
  for (auto _ : state)
    for (int k = 0; k < 200; ++k) sim.step();
  state.counters["ns/particle-step"] = benchmark::Counter(
      200.0 * static_cast<double>(sim.soil.particles.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pipe_contacts"] = static_cast<double>(sim.pipe_contacts().touching());
}
void BM_leave_out_pipe(benchmark::State& s) { run_coupled<Simulator<dem::Soil<Law>, CoupledPipe, none>>(s, false); }
void BM_leave_out_pipe_ground(benchmark::State& s) { run_coupled<Simulator<dem::Soil<Law>, CoupledPipe, ground::Still>>(s, true); }
}  // namespace

BENCHMARK(BM_leave_out_bare)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_rolling)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_cohesion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_damping)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_periodic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_no_walls)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_energy)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_simulator)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_pipe)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_leave_out_pipe_ground)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
