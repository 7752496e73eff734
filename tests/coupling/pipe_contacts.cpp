// Particles on a pipe: statics against beam theory, equilibrium of reactions, Coulomb slip, action
// and reaction to round-off, a sphere rolling over a bent joint, and the rolling cap, stiffness and
// stable step on a pipe.
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>
#include <random>

namespace coupling_test {
using namespace pipedem;
using beam::EulerBernoulli;
using beam::LinearElastic;

using Law = contact::LinearSpringDashpot;
using DampedSoil = dem::Soil<Law, none, integrate::LocalDamping<>, search::VerletCells>;
using NewmarkPipe = beam::Pipe<EulerBernoulli, LinearElastic, beam::SmallDisplacement, beam::Newmark>;

const auto tube = beam::AnnularSection::from_diameters(0.05, 0.04);
const LinearElastic hdpe{1.0e9, 0.4, 1000.0};

Law law(double mu) {
  Law l;
  l.normal_stiffness_npm = 1e5;
  l.tangential_stiffness_npm = 5e4;
  l.normal_damping_per_mass_ps = 200;
  l.tangential_damping_per_mass_ps = 100;
  l.friction_coefficient = mu;
  return l;
}

/// A simply supported pipe of n elements from x = 0 to L at height z (torsion held at node 0).
beam::Model pipe_model(int n, double l, double z) {
  auto m = beam::Model::straight(Vec3(0, 0, z), Vec3(l, 0, z), n, tube, hdpe);
  m.prescribed.push_back({0, 3, 0.0});
  return m;
}

TEST_CASE("one sphere at mid-span of a simply supported pipe: deflection P L^3 / (48 EI)") {
  const double l = 1.0, r = 0.02;
  DampedSoil soil;
  soil.law = law(0.5);
  soil.integrator.coefficient = 0.5;
  soil.time_step.time_step_s = 1e-4;
  soil.particles.add(Vec3(0.5, 0, 0.025 + r - 1e-5), r, 2500.0);
  Simulator<DampedSoil, NewmarkPipe, none> sim(soil);
  PipeSetup<NewmarkPipe, Law, none> setup{pipe_model(10, l, 0.0), hdpe, beam::Newmark{0.5, 0.25, 150.0, 0.0}, {PipeEnd::pinned, PipeEnd::pinned}, law(0.5)};
  setup.self_weight = false;
  sim.set_pipe(setup);
  sim.run_until(1.0);
  const double p = sim.soil.particles.mass_kg[0] * 9.81, ei = 1e9 * tube.second_moment_m4();
  const double w = -sim.pipe().displacements()[beam::Model::dof(5, 2)];
  CAPTURE(w);
  CHECK(w == doctest::Approx(p * l * l * l / (48 * ei)).epsilon(0.01));
  CHECK(sim.pipe_contacts().touching() == 1);
}

TEST_CASE("the same on a soil whose clock has run: the pipe starts at the soil's time, not at zero") {
  // the soil stepped alone for 0.5 s first (no gravity: nothing moves, only its clock), as a soil
  // after its pour is; the pipe's state is extrapolated to the soil's time at every force pass
  const double l = 1.0, r = 0.02, clock_s = 0.5;
  DampedSoil soil;
  soil.law = law(0.5);
  soil.integrator.coefficient = 0.5;
  soil.time_step.time_step_s = 1e-4;
  soil.particles.add(Vec3(0.5, 0, 0.025 + r - 1e-5), r, 2500.0);
  const Vec3 g = soil.gravity_mps2;
  soil.gravity_mps2.setZero();
  while (soil.time_s() < clock_s) soil.step();
  soil.gravity_mps2 = g;
  Simulator<DampedSoil, NewmarkPipe, none> sim(soil);
  PipeSetup<NewmarkPipe, Law, none> setup{pipe_model(10, l, 0.0), hdpe, beam::Newmark{0.5, 0.25, 150.0, 0.0}, {PipeEnd::pinned, PipeEnd::pinned}, law(0.5)};
  setup.self_weight = false;
  sim.set_pipe(setup);
  sim.run_until(clock_s + 1.0);
  CHECK(sim.pipe().time_s() == doctest::Approx(sim.time_s()).epsilon(1e-3));
  const double p = sim.soil.particles.mass_kg[0] * 9.81, ei = 1e9 * tube.second_moment_m4();
  const double w = -sim.pipe().displacements()[beam::Model::dof(5, 2)];
  CAPTURE(w);
  CHECK(w == doctest::Approx(p * l * l * l / (48 * ei)).epsilon(0.01));
  CHECK(sim.pipe_contacts().touching() == 1);
}

TEST_CASE("a column of spheres on a pipe: the supports carry its weight") {
  // five spheres in a frictionless chimney of walls above mid-span; pipe weight off
  const double l = 1.0, r = 0.02, gap = 1.0005 * r;
  DampedSoil soil;
  soil.law = law(0.5);
  Law wall = law(0.0);
  soil.wall_law = wall;
  soil.integrator.coefficient = 0.5;
  soil.time_step.time_step_s = 1e-4;
  for (int k = 0; k < 5; ++k) soil.particles.add(Vec3(0.5, 0, 0.025 + r + k * 2.0 * r * 1.0001), r, 2500.0);
  soil.walls = {walls::Wall::plane(Vec3(0.5 - gap, 0, 0), Vec3::UnitX()), walls::Wall::plane(Vec3(0.5 + gap, 0, 0), -Vec3::UnitX()),
                walls::Wall::plane(Vec3(0, -gap, 0), Vec3::UnitY()), walls::Wall::plane(Vec3(0, gap, 0), -Vec3::UnitY())};
  Simulator<DampedSoil, NewmarkPipe, none> sim(soil);
  PipeSetup<NewmarkPipe, Law, none> setup{pipe_model(10, l, 0.0), hdpe, beam::Newmark{0.5, 0.25, 150.0, 0.0}, {PipeEnd::pinned, PipeEnd::pinned}, law(0.5)};
  setup.self_weight = false;
  sim.set_pipe(setup);
  sim.run_until(1.5);
  const double weight = sim.soil.particles.mass_kg.sum() * 9.81;
  const auto& reaction = sim.pipe().reactions();
  const double carried = reaction[beam::Model::dof(0, 2)] + reaction[beam::Model::dof(10, 2)];  // support forces on the pipe
  CAPTURE(carried);
  CHECK(carried == doctest::Approx(weight).epsilon(1e-3));
}

TEST_CASE("a pipe pulled under a column of spheres held against sliding and rotation: mu times the weight") {
  const double l = 1.0, r = 0.02, gap = 1.0005 * r, mu = 0.4;
  DampedSoil soil;
  soil.law = law(mu);
  soil.wall_law = law(0.0);
  soil.integrator.coefficient = 0.5;
  soil.time_step.time_step_s = 1e-4;
  for (int k = 0; k < 3; ++k) soil.particles.add(Vec3(0.5, 0, 0.025 + r + k * 2.0 * r * 1.0001), r, 2500.0);
  soil.particles.inertia_kgm2.setConstant(1e9);  // held against rotation
  soil.walls = {walls::Wall::plane(Vec3(0.5 - gap, 0, 0), Vec3::UnitX()), walls::Wall::plane(Vec3(0.5 + gap, 0, 0), -Vec3::UnitX()),
                walls::Wall::plane(Vec3(0, -gap, 0), Vec3::UnitY()), walls::Wall::plane(Vec3(0, gap, 0), -Vec3::UnitY())};
  using P = beam::Pipe<EulerBernoulli, LinearElastic, beam::SmallDisplacement, beam::Newmark>;
  Simulator<DampedSoil, P, ground::AxialMovement> sim(soil);
  // stiffness-proportional damping only: mass-proportional damping would resist the rigid pull
  PipeSetup<P, Law, none> setup{pipe_model(10, l, 0.0), hdpe, beam::Newmark{0.5, 0.25, 0.0, 2e-3}, {PipeEnd::pinned, PipeEnd::pinned}, law(mu)};
  setup.self_weight = false;
  sim.set_pipe(setup);
  // settle for 0.5 s, then pull both ends along +x at 5 mm/s
  sim.set_ground(ground::AxialMovement{{0.005, 0.01}}, Vec3(-1, -1, -1), Vec3(2, 1, 1), 0);
  double pulling = 0;
  sim.run_until(1.5, [&](const auto& s) {
    const auto& re = s.pipe().reactions();
    pulling = re[beam::Model::dof(0, 0)] + re[beam::Model::dof(10, 0)];
  });
  const double weight = sim.soil.particles.mass_kg.sum() * 9.81;
  CAPTURE(pulling);
  CHECK(pulling == doctest::Approx(mu * weight).epsilon(0.01));
}

TEST_CASE("action and reaction: particle and pipe forces and moments cancel in a dense random scene") {
  using Soil = dem::Soil<Law, contact::IwashitaOdaRolling>;
  Soil soil;
  soil.law = law(0.5);
  soil.rolling.rolling_stiffness_nm_per_rad = 0.5;
  soil.rolling.coefficient = 0.1;
  soil.time_step.time_step_s = 2e-5;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  // spheres scattered around a pipe bent into a gentle arc, many touching it
  for (int k = 0; k < 400; ++k) {
    const double x = 0.5 + 0.5 * u(rng), ang = pi * u(rng), rad = 0.025 + 0.018 + 0.012 * u(rng);
    soil.particles.add(Vec3(x, rad * std::cos(ang), 0.03 * std::sin(pi * x) + rad * std::sin(ang)), 0.018 + 0.004 * u(rng), 2500.0,
                       Vec3(u(rng), u(rng), u(rng)) * 0.1);
  }
  for (Eigen::Index k = 0; k < soil.particles.spin_radps.cols(); ++k) soil.particles.spin_radps.col(k) = Vec3(u(rng), u(rng), u(rng));
  soil.gravity_mps2.setZero();
  using P = beam::Pipe<EulerBernoulli, LinearElastic, beam::Corotational, beam::Newmark>;
  auto m = beam::Model::straight(Vec3(0, 0, 0), Vec3(1, 0, 0), 12, tube, hdpe);
  for (index_t k = 0; k < m.nodes(); ++k) m.nodes_m(2, k) = 0.03 * std::sin(pi * m.nodes_m(0, k));
  Simulator<Soil, P, none> sim(soil);
  PipeSetup<P, Law, contact::IwashitaOdaRolling> setup{m, hdpe, {}, {PipeEnd::free, PipeEnd::free}, law(0.5), sim.soil.rolling};
  setup.self_weight = false;
  setup.beam_every = 1;
  sim.set_pipe(setup);
  for (int k = 0; k < 50; ++k) sim.step();
  const auto& st = sim.pipe_state();
  const auto& loads = sim.pipe_loads();
  REQUIRE(sim.pipe_contacts().touching() > 20);
  for (const Vec3& o : {Vec3(0, 0, 0), Vec3(3, -2, 5)}) {
    Vec3 f = Vec3::Zero(), mo = Vec3::Zero();
    double scale = 0;
    for (const auto& c : sim.pipe_contacts().contacts()) {
      if (!c.touching) continue;
      const Vec3 x = sim.soil.particles.position_m.col(c.particle);
      f += c.force_on_particle_n;
      mo += (x - o).cross(c.force_on_particle_n) + c.torque_on_particle_nm;
      scale += c.force_on_particle_n.norm();
    }
    for (index_t k = 0; k < st.nodes(); ++k) {
      const Vec3 fn = loads.segment<3>(6 * k), mn = loads.segment<3>(6 * k + 3);
      f += fn;
      mo += (st.node_position_m.col(k) - o).cross(fn) + mn;
    }
    CAPTURE(scale);
    CHECK(f.norm() < 1e-12 * scale);
    CHECK(mo.norm() < 1e-12 * scale * 5.0);
  }
}

TEST_CASE("a sphere rolling over a joint bent by 12 degrees: one contact, the normal force continuous") {
  using Soil = dem::Soil<Law>;
  Soil soil;
  soil.law = law(0.5);
  soil.time_step.time_step_s = 2e-5;
  const double r = 0.02, rp = 0.025;
  // two elements meeting at the origin, sloping down by 3 and by 15 degrees: the top surface turns
  // down by 12 degrees at the joint, its outer side
  const double a1 = 3.0 * pi / 180.0, a2 = 15.0 * pi / 180.0;
  auto m = beam::Model::straight(Vec3(-0.3, 0, 0), Vec3(0.3, 0, 0), 2, tube, LinearElastic{1e14, 0.3, 1000});
  m.nodes_m.col(0) = Vec3(-0.3 * std::cos(a1), 0, 0.3 * std::sin(a1));
  m.nodes_m.col(2) = Vec3(0.3 * std::cos(a2), 0, -0.3 * std::sin(a2));
  m.fix(0);
  m.fix(2);
  const Vec3 along(std::cos(a1), 0, -std::sin(a1)), up(std::sin(a1), 0, std::cos(a1));  // the left element's axis and normal
  const Vec3 start = m.nodes_m.col(0) + 0.15 * along + (r + rp - 1e-6) * up;
  const double v0 = 0.2;
  soil.particles.add(start, r, 2500.0, v0 * along);
  soil.particles.spin_radps.col(0) = (v0 / r) * up.cross(along) * -1.0;  // rolling, not sliding
  using P = beam::Pipe<EulerBernoulli, LinearElastic, beam::SmallDisplacement, beam::Static>;
  Simulator<Soil, P, none> sim(soil);
  PipeSetup<P, Law, none> setup{m, LinearElastic{1e14, 0.3, 1000}, {}, {PipeEnd::free, PipeEnd::free}, law(0.5)};
  setup.self_weight = false;
  sim.set_pipe(setup);
  const double weight = sim.soil.particles.mass_kg[0] * 9.81;
  double previous = -1, worst_jump = 0;
  int most = 0, crossed = 0;
  for (int k = 0; k < 40000 && sim.soil.particles.position_m(0, 0) < 0.12; ++k) {
    sim.step();
    int touching = 0;
    double fn = 0;
    for (const auto& c : sim.pipe_contacts().contacts())
      if (c.touching) {
        ++touching;
        fn += c.normal_force_n;
      }
    most = std::max(most, touching);
    if (previous >= 0 && touching) worst_jump = std::max(worst_jump, std::abs(fn - previous));
    if (touching) previous = fn;
    crossed += sim.soil.particles.position_m(0, 0) > 0.0;
  }
  CHECK(crossed > 0);
  CHECK(most == 1);
  CAPTURE(worst_jump / weight);
  CHECK(worst_jump < 0.05 * weight);
}
}  // namespace coupling_test

namespace coupling_input_test {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
using Soil = dem::Soil<Law>;
using P = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::SmallDisplacement, beam::Newmark>;

TEST_CASE("bad coupled input: a pipe outside the soil's box, a step above the pipe contacts' limit") {
  const auto tube = beam::AnnularSection::from_diameters(0.05, 0.04);
  const beam::LinearElastic mat{1e9, 0.4, 1000};
  Soil soil;
  soil.warn = [](const std::string&) {};
  soil.law.normal_stiffness_npm = 1e4;
  soil.particles.add(Vec3(0.5, 0, 0.1), 0.02, 2500.0);
  {
    Simulator<Soil, P, none> sim(soil);
    sim.set_soil_box(Vec3(0, -0.5, -0.5), Vec3(1, 0.5, 0.5));
    sim.set_pipe({beam::Model::straight(Vec3(0, 0, 0), Vec3(1.2, 0, 0), 4, tube, mat), mat, {}, {PipeEnd::pinned, PipeEnd::pinned},
                  soil.law});
    CHECK_THROWS_WITH_AS(sim.prepare(), doctest::Contains("pipe node 4 coordinate 0"), input_error);
  }
  {
    Soil s = soil;
    s.time_step.time_step_s = 0.5 * 2.0 / std::sqrt(6.0 * 1e4 / s.particles.mass_kg[0]);  // fine for the grains
    Law stiff = soil.law;
    stiff.normal_stiffness_npm = 1e8;  // a pipe surface 1e4 times stiffer
    Simulator<Soil, P, none> sim(s);
    sim.set_pipe({beam::Model::straight(Vec3(0, 0, 0), Vec3(1, 0, 0), 4, tube, mat), mat, {}, {PipeEnd::pinned, PipeEnd::pinned}, stiff});
    CHECK_THROWS_WITH_AS(sim.prepare(), doctest::Contains("particle-pipe contacts"), input_error);
  }
  {
    // left to itself the step is cut to 0.2 of the pipe contacts' limit
    Law stiff = soil.law;
    stiff.normal_stiffness_npm = 1e8;
    Simulator<Soil, P, none> sim(soil);
    sim.set_pipe({beam::Model::straight(Vec3(0, 0, 0), Vec3(1, 0, 0), 4, tube, mat), mat, {}, {PipeEnd::pinned, PipeEnd::pinned}, stiff});
    sim.prepare();
    CHECK(sim.soil.dt_s() == doctest::Approx(0.2 * sim.pipe_contact_time_step_limit_s()));
  }
}
}  // namespace coupling_input_test

namespace coupling_test {
TEST_CASE("the bent centreline: the bow of an element is the cubic its end slopes and end points fix") {
  // y(x) = alpha x (L - x)(x - beta L), any cubic through both nodes, with slopes small enough
  // (about 1e-3) that the tangent's part across the chord is the slope to 1e-6
  const double l = 0.4, alpha = 0.02, beta = 0.3;
  const auto y = [&](double x) { return alpha * x * (l - x) * (x - beta * l); };
  const auto slope = [&](double x) { return alpha * ((l - x) * (x - beta * l) - x * (x - beta * l) + x * (l - x)); };
  coupling::PipeState st;
  st.node_position_m = Mat3X::Zero(3, 2);
  st.node_position_m.col(1) = Vec3(l, 0, 0);
  st.elements = {{0, 1}};
  st.end_tangent = {{Vec3(1, slope(0.0), 0).normalized(), Vec3(1, slope(l), 0).normalized()}};
  double worst = 0, biggest = 0;
  for (double s = 0.0; s <= 1.0; s += 0.05) {
    const Vec3 bow = st.bow_m(0, st.node_position_m.col(0), st.node_position_m.col(1), s);
    worst = std::max(worst, (bow - Vec3(0, y(s * l), 0)).norm());
    biggest = std::max(biggest, std::abs(y(s * l)));
  }
  CAPTURE(biggest);
  CHECK(worst < 1e-5 * biggest);
  CHECK(st.bow_bound_m(0, st.node_position_m.col(0), st.node_position_m.col(1)) >= biggest);
  // an element whose nodes turned with its chord is straight
  st.end_tangent = {{Vec3(1, 0, 0), Vec3(1, 0, 0)}};
  CHECK(st.bow_m(0, st.node_position_m.col(0), st.node_position_m.col(1), 0.4).norm() == 0.0);
}
}  // namespace coupling_test

namespace coupling_test {
/// A free pipe of 20 elements laid on a floor wall (z = 0) between two end walls it passes
/// through, torsion and the horizontal rigid motions held; `k` per node against the walls. The
/// stiffness-proportional damping (beta 2e-4 s, as the examples' pipes) is needed: without it the
/// wall springs, seen a step late, ring (measured at k 1e4 N/m: the floor's force 0-61 N about the 13.9 N weight).
template <class Sim>
void lay_on_floor(Sim& sim, double k, double l) {
  const double r = 0.025;
  auto m = beam::Model::straight(Vec3(0, 0, r), Vec3(l, 0, r), 20, tube, hdpe);
  m.prescribed.push_back({0, 0, 0.0});
  m.prescribed.push_back({0, 1, 0.0});
  m.prescribed.push_back({0, 3, 0.0});
  m.prescribed.push_back({20, 1, 0.0});
  PipeSetup<NewmarkPipe, Law, none> setup{m, hdpe, beam::Newmark{0.5, 0.25, 150.0, 2e-4}, {PipeEnd::free, PipeEnd::free}, law(0.5)};
  setup.wall_stiffness_npm = k;
  sim.set_pipe(setup);
}

DampedSoil floor_soil(double l) {
  DampedSoil soil;
  soil.law = law(0.5);
  soil.wall_law = law(0.5);
  soil.integrator.coefficient = 0.5;
  soil.time_step.time_step_s = 1e-4;
  soil.particles.add(Vec3(0.5 * l, 0.5, 0.02), 0.02, 2500.0);  // one grain on the floor, away from the pipe
  soil.walls = {walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ()), walls::Wall::plane(Vec3::Zero(), Vec3::UnitX()),
                walls::Wall::plane(Vec3(l, 0, 0), -Vec3::UnitX())};
  return soil;
}

TEST_CASE("a pipe on the floor wall: the floor carries its weight, it sinks by the node's weight over k, the end walls do not push") {
  const double l = 2.0, k = 1e5;
  Simulator<DampedSoil, NewmarkPipe, none> sim(floor_soil(l));
  lay_on_floor(sim, k, l);
  sim.run_until(1.0);
  const double weight = hdpe.density_kgm3 * tube.area_m2() * l * 9.81, node_weight = weight / 20.0;
  const auto& load = sim.pipe_loads();
  double up = 0, along = 0;
  for (Eigen::Index n = 0; n <= 20; ++n) up += load[6 * n + 2], along += std::abs(load[6 * n]);
  CAPTURE(up);
  CHECK(up == doctest::Approx(weight).epsilon(1e-3));
  CHECK(along == 0.0);  // the end walls run across the pipe: no contact with them
  // mid-span, 6 / lambda from the ends (lambda of the springs k per node spacing): w = q / k
  const double sunk = -sim.pipe().displacements()[beam::Model::dof(10, 2)];
  CAPTURE(sunk);
  CHECK(sunk == doctest::Approx(node_weight / k).epsilon(0.01));
}

TEST_CASE("a pipe on the floor wall without wall stiffness sinks through it; a negative stiffness is refused") {
  const double l = 2.0;
  {
    Simulator<DampedSoil, NewmarkPipe, none> sim(floor_soil(l));
    lay_on_floor(sim, 0.0, l);
    sim.run_until(0.3);
    // a rigid fall against the mass-proportional damping alpha: z = (g / alpha)(t - (1 - e^(-alpha t)) / alpha)
    const double alpha = 150.0, t = sim.time_s(), fallen = 9.81 / alpha * (t - (1.0 - std::exp(-alpha * t)) / alpha);
    CHECK(-sim.pipe().displacements()[beam::Model::dof(10, 2)] == doctest::Approx(fallen).epsilon(0.01));
  }
  Simulator<DampedSoil, NewmarkPipe, none> sim(floor_soil(l));
  lay_on_floor(sim, -1.0, l);
  CHECK_THROWS_WITH_AS(sim.prepare(), doctest::Contains("pipe.wall_stiffness_npm"), input_error);
  // a soil that tracks energy refuses the pipe-wall springs (they are not in its account)
  using EnergySoil = dem::Soil<Law, none, integrate::VelocityVerlet, search::VerletCells, none, none, dem::TrackEnergy>;
  EnergySoil tracked;
  tracked.law = law(0.5);
  tracked.time_step.time_step_s = 1e-4;
  tracked.particles.add(Vec3(0.5 * l, 0.5, 0.02), 0.02, 2500.0);
  Simulator<EnergySoil, NewmarkPipe, none> energy_sim(tracked);
  lay_on_floor(energy_sim, 1e5, l);
  CHECK_THROWS_WITH_AS(energy_sim.prepare(), doctest::Contains("tracks energy"), input_error);
}
}  // namespace coupling_test

namespace coupling_test {
using RollingSoil = dem::Soil<contact::CundallStrack, contact::YadeRolling>;
using StaticSteelPipe = beam::Pipe<EulerBernoulli, LinearElastic, beam::SmallDisplacement, beam::Static>;

/// A grain of radius r on top of a pipe of radius rp along x, `overlap` into it, spinning about y and
/// moving along the pipe so that its contact point does not slip.
void add_grain_rolling_on_pipe(RollingSoil& soil, double r, double rp, double overlap, double spin_radps) {
  soil.gravity_mps2.setZero();
  soil.particles.add(Vec3(0.5, 0, rp + r - overlap), r, 2500.0, Vec3((r - 0.5 * overlap) * spin_radps, 0, 0));
  soil.particles.spin_radps.col(0) = Vec3(0, spin_radps, 0);
}

/// A fixed steel pipe of radius rp from x = 0 to 1 m, two elements, contacts with the soil's laws.
void set_fixed_steel_pipe(Simulator<RollingSoil, StaticSteelPipe, none>& sim, double rp) {
  const auto section = beam::AnnularSection::from_diameters(2 * rp, 1.6 * rp);
  const LinearElastic steel{2e11, 0.3, 7850.0};
  auto m = beam::Model::straight(Vec3(0, 0, 0), Vec3(1, 0, 0), 2, section, steel);
  for (index_t k = 0; k < 3; ++k) m.fix(k);
  PipeSetup<StaticSteelPipe, contact::CundallStrack, contact::YadeRolling> setup{
      m, steel, {}, {PipeEnd::fixed, PipeEnd::fixed}, sim.soil.law, sim.soil.rolling};
  setup.self_weight = false;
  sim.set_pipe(setup);
}

/// The rolling moment on the one touching grain: its torque less the tangential force's.
template <class Sim, class Contact>
Vec3 rolling_moment_on_grain(const Sim& sim, const Contact& c, double r, double rp) {
  const Vec3 x = sim.soil.particles.position_m.col(c.particle);
  const double dist = std::hypot(x.y(), x.z()), li = r - 0.5 * (r + rp - dist);
  const Vec3 n = Vec3(0, x.y(), x.z()) / dist;
  return c.torque_on_particle_nm + li * n.cross(c.force_on_particle_n);
}

TEST_CASE("a grain rolling on a pipe is capped at eta_r r F_N, as on a wall, whatever the pipe's radius") {
  // Yade's facets (paper 004's pipe) cap the rolling moment at eta_r times the grain's radius times
  // F_N; a pipe ten times larger must not hold the grain ten times harder
  const double r = 0.02, overlap = 1e-4, spin = 100.0, eta = 0.01;
  for (const double rp : {0.025, 0.25}) {
    CAPTURE(rp);
    RollingSoil soil;
    soil.law = {1e8, 0.7, 30.0};
    soil.rolling = {.stiffness_coefficient = 0.15, .moment_coefficient = eta};
    soil.time_step.time_step_s = 1e-5;  // spin * dt * k_r well above the cap
    add_grain_rolling_on_pipe(soil, r, rp, overlap, spin);
    Simulator<RollingSoil, StaticSteelPipe, none> sim(soil);
    set_fixed_steel_pipe(sim, rp);
    sim.step();
    REQUIRE(sim.pipe_contacts().touching() == 1);
    for (const auto& c : sim.pipe_contacts().contacts()) {
      if (!c.touching) continue;
      const Vec3 rolling = rolling_moment_on_grain(sim, c, r, rp);
      CHECK(rolling.norm() == doctest::Approx(eta * r * c.normal_force_n).epsilon(1e-9));
      CHECK(rolling.y() < 0.0);  // against the spin
    }
  }
}

TEST_CASE("a grain's rolling stiffness on a pipe, and the stable step it sets, take the grain's radius as the lever") {
  // paper 004 eq. 8: K_r = beta_r r^2 K_T with the lever of a wall (the cap above), K_T = alpha K_N and
  // K_N = 2E r 2E R / (2E r + 2E R) (eq. 2); a lone rolling mode is stable below 2 sqrt(I / K_r)
  const double r = 0.02, overlap = 1e-4, spin = 1.0, E = 1e8, alpha = 0.7, beta = 10.0;
  for (const double rp : {0.025, 0.25}) {
    CAPTURE(rp);
    RollingSoil soil;
    soil.law = {E, alpha, 30.0};
    soil.rolling = {.stiffness_coefficient = beta, .moment_coefficient = 100.0};  // far below the cap
    soil.time_step.time_step_s = 1e-6;
    add_grain_rolling_on_pipe(soil, r, rp, overlap, spin);
    Simulator<RollingSoil, StaticSteelPipe, none> sim(soil);
    set_fixed_steel_pipe(sim, rp);
    const double kn = (2 * E * r) * (2 * E * rp) / (2 * E * r + 2 * E * rp), kr = beta * r * r * alpha * kn;
    const double inertia = sim.soil.particles.inertia_kgm2[0];
    for (int k = 0; k < 3; ++k) sim.step();
    // the rolling mode is the fastest here (beta_r 10: K_r / I = 25 K_T / m against 3.5 K_T / m); the
    // simulator assumes two pipe contacts per grain, so omega^2 = 2 K_r / I
    CHECK(sim.pipe_contact_time_step_limit_s() == doctest::Approx(2.0 * std::sqrt(inertia / (2.0 * kr))).epsilon(1e-12));
    REQUIRE(sim.pipe_contacts().touching() == 1);
    for (const auto& c : sim.pipe_contacts().contacts()) {
      if (!c.touching) continue;
      REQUIRE(c.history.rolling.angle_rad.norm() > 0.0);
      CHECK(rolling_moment_on_grain(sim, c, r, rp).norm() == doctest::Approx(kr * c.history.rolling.angle_rad.norm()).epsilon(1e-9));
    }
  }
}
}  // namespace coupling_test
