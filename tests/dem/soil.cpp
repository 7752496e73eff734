// The composed soil: histories carried across rebuilds, the same bits for any thread count, and
// input validation before the first step.
#include <doctest/doctest.h>

#include <omp.h>

#include <filesystem>

#include "../support/scenes.hpp"

namespace soil_test {
using namespace pipedem;

template <class Search>
using Frictional = dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::VelocityVerlet, Search>;

using test::same_bits;

template <class SoilT>
void configure(SoilT& soil) {
  soil.law = {.normal_stiffness_npm = 5e4, .tangential_stiffness_npm = 1.5e4, .normal_damping_per_mass_ps = 3767,
              .friction_coefficient = 0.5, .no_tension = false};
  soil.rolling = {.stiffness_coefficient = 0.5, .moment_coefficient = 0.1};
  soil.time_step.time_step_s = 2e-5;
  soil.warn = [](const std::string&) {};
}

TEST_CASE("Verlet pairs with a skin give the same bits as a search at every step") {
  // Brute force with no skin rebuilds every step, so its histories are carried by key at every
  // step; the Verlet list keeps them in place between rebuilds. Zero forces of the extra
  // candidate pairs add nothing, so the two runs must agree to the bit. Sums follow memory order
  // (contact_list.hpp), so the Verlet run keeps the input order like brute force.
  Frictional<search::BruteForce> every;
  Frictional<search::VerletCells> verlet;
  configure(every);
  configure(verlet);
  verlet.search.skin = 1e-3;
  verlet.reorder_by_cell = false;
  test::lattice(every, 5, 3e-3, 5e-3);
  test::lattice(verlet, 5, 3e-3, 5e-3);
  every.walls[0].velocity_mps = verlet.walls[0].velocity_mps = Vec3(0, 0.05, 0);  // shear the x-low wall
  for (int k = 0; k < 10000; ++k) {
    every.step();
    verlet.step();
  }
  CHECK(verlet.rebuild_count() >= 3);
  CHECK(verlet.rebuild_count() < every.rebuild_count() / 5);
  CHECK(every.touching_pairs() > 100);
  CHECK(same_bits(test::by_id(verlet, verlet.particles.position_m), test::by_id(every, every.particles.position_m)));
  CHECK(same_bits(test::by_id(verlet, verlet.particles.spin_radps), test::by_id(every, every.particles.spin_radps)));
}

TEST_CASE("the closing half taken in the gather pass gives the bits of its own pass") {
  // step() closes each particle right after its sum; step(add_forces) with a callable that adds
  // nothing closes in a pass of its own, after the callable. Same arithmetic, so the same bits,
  // with plain velocity Verlet and with local damping (which changes the forces first).
  auto run = [](auto fused, auto separate) {
    for (auto* s : {&fused, &separate}) {
      configure(*s);
      test::lattice(*s, 5, 3e-3, 5e-3);
      s->walls[0].velocity_mps = Vec3(0, 0.05, 0);
      if constexpr (requires { s->integrator.coefficient; }) s->integrator.coefficient = 0.3;
    }
    for (int k = 0; k < 10000; ++k) {
      fused.step();
      separate.step([](dem::ParticleSet&) {});
    }
    CHECK(fused.rebuild_count() >= 3);
    CHECK(fused.touching_pairs() > 100);
    CHECK(same_bits(fused.particles.position_m, separate.particles.position_m));
    CHECK(same_bits(fused.particles.velocity_mps, separate.particles.velocity_mps));
    CHECK(same_bits(fused.particles.spin_radps, separate.particles.spin_radps));
  };
  run(Frictional<search::VerletCells>{}, Frictional<search::VerletCells>{});
  using Damped = dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::LocalDamping<>, search::VerletCells>;
  run(Damped{}, Damped{});
}

TEST_CASE("a periodic axis: the Verlet list agrees with a search at every step" * doctest::test_suite("slow")) {
  using P = dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::VelocityVerlet,
                      search::BruteForce, none, walls::Periodic<0>>;
  using V = dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::VelocityVerlet,
                      search::VerletCells, none, walls::Periodic<0>>;
  P every;
  V verlet;
  configure(every);
  configure(verlet);
  verlet.search.skin = 1e-3;
  const Vec3 box = test::lattice(every, 5, 3e-3, 5e-3, 1, false);
  test::lattice(verlet, 5, 3e-3, 5e-3, 1, false);
  for (auto* w : {&every.walls, &verlet.walls}) *w = walls::box(Vec3::Zero(), box, 0b011100);  // no x walls
  every.periodic = verlet.periodic = {0.0, box.x()};
  for (int k = 0; k < 1500; ++k) {
    for (auto* p : {&every.particles, &verlet.particles}) p->velocity_mps.row(0).array() += 1e-4;  // drift across
    every.step();
    verlet.step();
  }
  // wrapping happens at different steps, so compare the minimum-image difference
  double worst = 0;
  const Mat3X a = test::by_id(every, every.particles.position_m), b = test::by_id(verlet, verlet.particles.position_m);
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    Vec3 d = a.col(i) - b.col(i);
    every.periodic.minimum_image(d);
    worst = std::max(worst, d.norm());
  }
  CHECK(worst < 1e-9);
}

// 3 threads (more than this 2-core machine has): a middle thread computes the shared pairs of both
// its boundaries, the upper part of the one below and the lower part of the one above.
TEST_CASE("1, 2 and 3 threads give the same bits over 1000 steps of 2e4 particles" * doctest::test_suite("slow")) {
  std::size_t touching = 0;
  auto run = [&touching](int threads, int& used, std::size_t& rebuilds) {
    omp_set_num_threads(threads);
    Frictional<search::VerletCells> soil;
    configure(soil);
    soil.search.skin = 5e-4;
    test::lattice(soil, 18, 4e-3, 5e-3);  // two lattices of 18 x 18 x 36, the second above the first
    test::lattice(soil, 18, 4e-3, 5e-3, 2);
    for (index_t i = soil.particles.size() / 2; i < soil.particles.size(); ++i) soil.particles.position_m(2, i) += 0.4;
    test::random_velocities(soil, 0.3, 3);  // collisions across every thread's boundary
    soil.walls = walls::box(Vec3::Zero(), Vec3(0.2, 0.2, 1.0), 0b011111);
    soil.run(1000);
    touching = soil.touching_pairs();
    used = soil.threads_used();
    rebuilds = soil.rebuild_count();
    dem::ParticleSet p = soil.particles;
    p.position_m = test::by_id(soil, soil.particles.position_m);
    p.velocity_mps = test::by_id(soil, soil.particles.velocity_mps);
    p.spin_radps = test::by_id(soil, soil.particles.spin_radps);
    return p;
  };
  int used1 = 0, used2 = 0, used3 = 0;
  std::size_t reb1 = 0, reb2 = 0, reb3 = 0;
  const auto one = run(1, used1, reb1);
  const auto two = run(2, used2, reb2);
  const auto three = run(3, used3, reb3);
  omp_set_num_threads(omp_get_num_procs());
  CHECK(one.size() >= 20000);
  CHECK(touching > 200);  // at the end; the collisions are brief (about 15 steps), so many more over the run
  CHECK(used1 == 1);
  CHECK(used2 == 2);
  CHECK(used3 == 3);
  CHECK(reb1 >= 4);  // the first build and at least 3 rebuilds
  CHECK(reb1 == reb2);
  CHECK(reb1 == reb3);
  for (const auto* other : {&two, &three}) {
    CHECK(same_bits(one.position_m, other->position_m));
    CHECK(same_bits(one.velocity_mps, other->velocity_mps));
    CHECK(same_bits(one.spin_radps, other->spin_radps));
  }
}

TEST_CASE("two threads' ranges share the touching pairs, not the particles") {
  // A block of grains in contact (spacing 1.98 r: each owns up to three touching pairs) under as
  // many grains apart (spacing 3 r). In cell order (z slowest) the block takes the first half of
  // the indices, so equal particle counts would give the first thread every touching pair.
  omp_set_num_threads(2);
  Frictional<search::VerletCells> soil;
  configure(soil);
  const double r = 2e-3;
  const int n = 16;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) soil.particles.add(Vec3((i + 0.5) * 1.98 * r, (j + 0.5) * 1.98 * r, (k + 0.5) * 1.98 * r), r, 2500.0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) soil.particles.add(Vec3((i + 0.5) * 3 * r, (j + 0.5) * 3 * r, (n + 1.0) * 1.98 * r + (k + 0.5) * 3 * r), r, 2500.0);
  soil.run(1);
  omp_set_num_threads(omp_get_num_procs());
  const auto& ranges = soil.thread_ranges();
  REQUIRE(ranges.size() == 3);
  CHECK(ranges.back() == soil.particles.size());
  // brute force: the touching pairs by the range of their smaller index
  std::size_t in_range[2] = {0, 0}, below_half = 0;
  const index_t count = soil.particles.size();
  for (index_t i = 0; i < count; ++i)
    for (index_t j = i + 1; j < count; ++j) {
      const double rs = soil.particles.radius_m[i] + soil.particles.radius_m[j];
      if ((soil.particles.position_m.col(i) - soil.particles.position_m.col(j)).squaredNorm() >= rs * rs) continue;
      ++in_range[i >= ranges[1]];
      below_half += i < count / 2;
    }
  const std::size_t touching = in_range[0] + in_range[1];
  CHECK(touching == static_cast<std::size_t>(3 * n * n * (n - 1)));  // the block's: n^2 (n - 1) along each axis
  CHECK(below_half == touching);                                      // an equal split's first range: all of them
  const double mean = 0.5 * static_cast<double>(touching);
  CHECK(std::abs(static_cast<double>(in_range[0]) - mean) < 0.15 * mean);
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const input_error& e) {
    return e.what();
  }
  return "no input_error";
}

// slow (25,000 steps of two soils, about a minute under the sanitizers): the sanitizer pass still
// runs the scattering path's wall loads (the checkpoint test below) and the gathering path's wall
// forces (the lid's energy test, tests/dem/energy.cpp)
TEST_CASE("wall loads: grains come to rest in a box and its walls carry their weight" * doctest::test_suite("slow")) {
  // At rest the walls hold the grains up: the loads on them add up to the grains' weight, sum m g
  // (Newton), the grains push the side walls outwards, and the floor carries what the side walls'
  // friction does not. Read from the scattering path and from the gather path of an
  // energy-tracking soil (another summation), the same loads to round-off.
  using Tracked = dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::VelocityVerlet, search::VerletCells, none, none,
                            dem::TrackEnergy>;
  Frictional<search::VerletCells> soil;
  Tracked tracked;
  configure(soil);
  configure(tracked);
  soil.keep_wall_loads = true;
  const Vec3 box = test::lattice(soil, 5, 3e-3, 5e-3);
  test::lattice(tracked, 5, 3e-3, 5e-3);
  CHECK_THROWS_AS(Frictional<search::VerletCells>{}.wall_load_n(0), std::logic_error);
  for (int k = 0; k < 25000; ++k) {
    soil.step();
    tracked.step();
  }
  const Vec3 weight = soil.particles.mass_kg.sum() * soil.gravity_mps2;
  Vec3 total = Vec3::Zero();
  for (std::size_t w = 0; w < soil.walls.size(); ++w) total += soil.wall_load_n(w);
  CHECK(soil.particles.kinetic_energy_j() < 1e-6 * weight.norm() * box.z());  // at rest: almost no kinetic energy left
  CHECK((total - weight).norm() < 1e-3 * weight.norm());
  // walls::box: x low, x high, y low, y high, z low (the floor)
  const Vec3 floor = soil.wall_load_n(4);
  CHECK(floor.z() < 0.0);
  CHECK(floor.z() >= weight.z() * (1 + 1e-3));
  CHECK(soil.wall_load_n(0).x() < 0.0);  // the grains push the x walls outwards (the floor's friction may take a part)
  CHECK(soil.wall_load_n(1).x() > 0.0);
  for (std::size_t w = 0; w < soil.walls.size(); ++w) CHECK((tracked.wall_load_n(w) - soil.wall_load_n(w)).norm() < 1e-9 * weight.norm());
  CHECK_THROWS_AS(soil.wall_load_n(soil.walls.size()), input_error);
}

TEST_CASE("a soil read back from its checkpoint reads the wall loads of its last step, to the bit") {
  // a servo wall (a triaxial cell's piston) reads the last step's loads before the next step: a
  // resumed run must read what the stopped one would have (independent reference: the soil saved)
  Frictional<search::VerletCells> soil, back;
  for (auto* s : {&soil, &back}) {
    configure(*s);
    s->keep_wall_loads = true;
    test::lattice(*s, 4, 3e-3, 5e-3);
  }
  for (int k = 0; k < 2000; ++k) soil.step();
  const auto path = std::filesystem::temp_directory_path() / "pipedem_wall_loads_checkpoint.bin";
  dem::save_checkpoint(soil, path, [](io::StateWriter&) {});
  dem::load_checkpoint(back, path, [](io::StateReader&) {});
  std::filesystem::remove(path);
  REQUIRE(soil.wall_load_n(4).norm() > 0.0);
  for (std::size_t w = 0; w < soil.walls.size(); ++w) CHECK(back.wall_load_n(w) == soil.wall_load_n(w));  // exact, element by element
}

TEST_CASE("bad input throws input_error naming the field, its value and the allowed range") {
  using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce>;
  auto make = [] {
    S s;
    s.law = {.normal_stiffness_npm = 1e4, .friction_coefficient = 0.5};
    s.particles.add(Vec3::Zero(), 0.01, 2500);
    s.time_step.time_step_s = 1e-5;
    s.warn = [](const std::string&) {};
    return s;
  };
  CHECK(message_of([] { dem::ParticleSet p; p.add(Vec3::Zero(), -0.01, 2500); }) ==
        "particle.radius_m = -0.01 is invalid; allowed: finite and > 0");
  CHECK(message_of([] { dem::ParticleSet p; p.add(Vec3::Zero(), 0.0, 2500); }).find("particle.radius_m = 0") == 0);
  CHECK(message_of([] { dem::ParticleSet p; p.add(Vec3::Zero(), 0.01, 0.0); }) ==
        "particle.density_kgm3 = 0 is invalid; allowed: finite and > 0");
  CHECK(message_of([] { dem::ParticleSet p; p.add(Vec3(std::nan(""), 0, 0), 0.01, 2500); }).find("particle.position_m = nan") == 0);
  CHECK(message_of([&] { auto s = make(); s.law.friction_coefficient = -0.1; s.prepare(); }) ==
        "linear_spring_dashpot.friction_coefficient = -0.1 is invalid; allowed: finite and >= 0");
  CHECK(message_of([&] { auto s = make(); s.time_step.time_step_s = -1e-6; s.prepare(); }).find("time_step.time_step_s = -1e-06") == 0);
  CHECK(message_of([&] { auto s = make(); s.particles.position_m(1, 0) = std::nan(""); s.prepare(); }).find("particle.position_m") == 0);
  const std::string above = message_of([&] { auto s = make(); s.time_step.time_step_s = 1.0; s.prepare(); });
  CHECK(above.find("time_step.time_step_s = 1 is invalid; allowed: <= ") == 0);
  CHECK(above.find("stable limit") != std::string::npos);
  // a forced step is accepted
  auto forced = make();
  forced.time_step.time_step_s = 1.0;
  forced.time_step.force = true;
  CHECK_NOTHROW(forced.prepare());
}

TEST_CASE("a state that turns non-finite stops with instability_error naming step, time and particle") {
  using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce>;
  S s;
  s.law = {.normal_stiffness_npm = 1e4};
  s.particles.add(Vec3::Zero(), 0.01, 2500);
  s.particles.add(Vec3(0.5, 0, 0), 0.01, 2500);
  s.time_step.time_step_s = 1e-5;
  s.run(3);
  s.particles.velocity_mps(0, 1) = std::numeric_limits<double>::infinity();
  try {
    s.step();
    FAIL("no instability_error");
  } catch (const instability_error& e) {
    CHECK(e.step() == 4);
    CHECK(std::string(e.what()).find("particle id 1") != std::string::npos);
    CHECK(std::string(e.what()).find("step 4, t = 4e-05 s") != std::string::npos);
  }
}
}  // namespace soil_test
