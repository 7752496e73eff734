// Packings: clipped sphere volumes and porosity against geometry, random clouds against brute
// force, size distributions against their moments, files round trip, deposition and radius
// expansion against their targets.
#include <doctest/doctest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <pipedem/dem.hpp>
#include <pipedem/contact.hpp>
#include <pipedem/integrate.hpp>
#include <pipedem/walls/box.hpp>

namespace packing_test {
using namespace pipedem;

TEST_CASE("a sphere clipped by a box: whole, half, quarter, eighth, a cap and a slab") {
  const double r = 0.3, full = 4.0 / 3.0 * pi * r * r * r;
  const Vec3 lo(0, 0, 0), hi(1, 1, 1);
  CHECK(dem::sphere_in_box_volume_m3(Vec3(0.5, 0.5, 0.5), r, lo, hi) == doctest::Approx(full).epsilon(1e-12));
  CHECK(dem::sphere_in_box_volume_m3(Vec3(0.5, 0.5, 0.0), r, lo, hi) == doctest::Approx(full / 2).epsilon(1e-8));
  CHECK(dem::sphere_in_box_volume_m3(Vec3(0.5, 1.0, 0.5), r, lo, hi) == doctest::Approx(full / 2).epsilon(1e-8));
  CHECK(dem::sphere_in_box_volume_m3(Vec3(0.0, 1.0, 0.5), r, lo, hi) == doctest::Approx(full / 4).epsilon(1e-8));
  CHECK(dem::sphere_in_box_volume_m3(Vec3(1.0, 0.0, 1.0), r, lo, hi) == doctest::Approx(full / 8).epsilon(1e-8));
  CHECK(dem::sphere_in_box_volume_m3(Vec3(2.0, 0.5, 0.5), r, lo, hi) == 0.0);
  // a cap of height h beyond a face: pi h^2 (3 r - h) / 3 outside
  for (double h : {0.05, 0.17, 0.29}) {
    const double cap = pi * h * h * (3 * r - h) / 3;
    CHECK(dem::sphere_in_box_volume_m3(Vec3(0.5, 1.0 - r + h, 0.5), r, lo, hi) == doctest::Approx(full - cap).epsilon(1e-8));
    CHECK(dem::sphere_in_box_volume_m3(Vec3(0.5, 0.5, r - h), r, lo, hi) == doctest::Approx(full - cap).epsilon(1e-8));
  }
  // a slab |x - cx| < a through the centre: pi (2 a r^2 - 2 a^3 / 3)
  const double a = 0.1;
  CHECK(dem::sphere_in_box_volume_m3(Vec3(0.5, 0.5, 0.5), r, Vec3(0.4, 0, 0), Vec3(0.6, 1, 1)) ==
        doctest::Approx(pi * (2 * a * r * r - 2 * a * a * a / 3)).epsilon(1e-8));
  CHECK(dem::sphere_in_box_volume_m3(Vec3(0.5, 0.5, 0.5), r, Vec3(0, 0, 0.4), Vec3(1, 1, 0.6)) ==
        doctest::Approx(pi * (2 * a * r * r - 2 * a * a * a / 3)).epsilon(1e-8));
}

TEST_CASE("porosity of a simple cubic lattice is 1 - pi/6 for any box of whole periods") {
  dem::ParticleSet p;
  const double a = 0.01;
  for (int i = -2; i < 10; ++i)
    for (int j = -2; j < 10; ++j)
      for (int k = -2; k < 10; ++k) p.add(Vec3(i * a, j * a, k * a), 0.5 * a, 2650.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, a);
  for (int t = 0; t < 5; ++t) {
    const Vec3 lo(u(rng), u(rng), u(rng));
    CHECK(dem::porosity(p, lo, lo + Vec3(5 * a, 4 * a, 6 * a)) == doctest::Approx(1.0 - pi / 6.0).epsilon(1e-6));
  }
  CHECK_THROWS_AS(dem::porosity(p, Vec3(0, 0, 0), Vec3(1, 0, 1)), input_error);
}

TEST_CASE("coordination number of a cubic lattice in contact: 6 (n - 1) / n") {
  dem::Soil<contact::LinearSpringDashpot> soil;
  soil.law.normal_stiffness_npm = 1e4;
  soil.warn = [](const std::string&) {};
  const int n = 6;
  const double a = 0.01;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) soil.particles.add(Vec3(i * a, j * a, k * a), 0.5 * a * 1.001, 2650.0);
  soil.gravity_mps2.setZero();
  soil.prepare();
  CHECK(dem::coordination_number(soil) == doctest::Approx(6.0 * (n - 1) / n));
}

TEST_CASE("size distributions: uniform diameter and volume fractions by their moments") {
  std::mt19937_64 rng(7);
  auto uni = dem::SizeDistribution::uniform_diameter(0.02, 0.06);
  double s = 0, s3 = 0, lo = 1, hi = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double d = uni.draw(rng);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    s += d;
    s3 += d * d * d;
  }
  CHECK(lo >= 0.02);
  CHECK(hi <= 0.06);
  CHECK(s / n == doctest::Approx(0.04).epsilon(3e-3));
  CHECK(s3 / n == doctest::Approx(uni.mean_cube_m3()).epsilon(5e-3));
  CHECK(uni.mean_cube_m3() == doctest::Approx((std::pow(0.06, 4) - std::pow(0.02, 4)) / (4 * 0.04)));
  // a grading by volume: 30 % of 1 cm, 70 % of 2 cm; by number the 1 cm grains are 3.43 times as many
  auto grading = dem::SizeDistribution::volume_fractions({0.01, 0.02}, {0.3, 0.7});
  double v1 = 0, v2 = 0;
  for (int k = 0; k < n; ++k) {
    const double d = grading.draw(rng);
    (d < 0.015 ? v1 : v2) += d * d * d;
  }
  CHECK(v1 / (v1 + v2) == doctest::Approx(0.3).epsilon(0.02));
  CHECK(dem::SizeDistribution::monodisperse(0.01).draw(rng) == 0.01);
  CHECK_THROWS_AS(dem::SizeDistribution::uniform_diameter(0.06, 0.02), input_error);
  CHECK_THROWS_AS(dem::SizeDistribution::volume_fractions({0.01}, {0.3, 0.7}), input_error);
  CHECK_THROWS_AS(dem::SizeDistribution::volume_fractions({-0.01}, {1.0}), input_error);
}

TEST_CASE("a random cloud: inside the box, out of the cylinder, no pair overlapping (brute force)") {
  dem::ParticleSet p;
  p.add(Vec3(0.1, 0.1, 0.1), 0.02, 2650.0);  // one already there
  dem::CloudSettings s;
  s.lo_m = Vec3(0, 0, 0);
  s.hi_m = Vec3(0.4, 0.2, 0.3);
  s.solid_fraction = 0.3;
  s.gap_m = 1e-4;
  const dem::CylinderKeepOut pipe{Vec3(0, 0.1, 0.15), Vec3(1, 0.1, 0.15), 0.04};
  const auto report = dem::random_cloud(p, dem::SizeDistribution::uniform_diameter(0.01, 0.02), s, pipe);
  CHECK(report.placed == report.requested);
  CHECK(report.placed > 1000);
  CHECK(report.solid_fraction == doctest::Approx(0.3).epsilon(0.05));
  REQUIRE(p.size() == report.placed + 1);
  std::size_t overlaps = 0, outside = 0, in_pipe = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const Vec3 x = p.position_m.col(k);
    const double r = p.radius_m[k];
    outside += ((x.array() - r) < s.lo_m.array()).any() || ((x.array() + r) > s.hi_m.array()).any();
    in_pipe += std::hypot(x.y() - 0.1, x.z() - 0.15) < 0.04 + r;
    for (std::size_t j = 0; j < i; ++j)
      overlaps += (x - p.position_m.col(static_cast<Eigen::Index>(j))).norm() < r + p.radius_m[static_cast<Eigen::Index>(j)] + s.gap_m;
  }
  CHECK(overlaps == 0);
  CHECK(outside == 0);
  CHECK(in_pipe == 0);
  // the same seed gives the same cloud; removing the pipe's volume afterwards leaves none in it
  dem::ParticleSet q;
  dem::random_cloud(q, dem::SizeDistribution::uniform_diameter(0.01, 0.02), s);
  dem::ParticleSet q2;
  dem::random_cloud(q2, dem::SizeDistribution::uniform_diameter(0.01, 0.02), s);
  CHECK(q.position_m == q2.position_m);
  const auto before = q.size();
  const auto removed = dem::remove_inside(q, pipe);
  CHECK(removed > 0);
  CHECK(q.size() == before - removed);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    CHECK_FALSE(pipe(q.position_m.col(k), q.radius_m[k]));
  }
  s.solid_fraction = 0.6;
  CHECK_THROWS_AS(dem::random_cloud(q, dem::SizeDistribution::monodisperse(0.01), s), input_error);
}

TEST_CASE("a packing file round-trips to the bit and refuses malformed input") {
  dem::ParticleSet p;
  dem::CloudSettings s;
  s.hi_m = Vec3(0.1, 0.1, 0.1);
  s.material = 3;
  dem::random_cloud(p, dem::SizeDistribution::uniform_diameter(0.005, 0.01), s);
  const std::string path = "packing_roundtrip.txt";
  dem::save_packing(path, p, s.lo_m, s.hi_m);
  const auto back = dem::load_packing(path);
  CHECK(back.particles.size() == p.size());
  CHECK(back.particles.position_m == p.position_m);
  CHECK(back.particles.radius_m == p.radius_m);
  CHECK(back.particles.mass_kg == p.mass_kg);
  CHECK(back.particles.material == p.material);
  CHECK(back.hi_m == s.hi_m);
  std::remove(path.c_str());  // leave nothing behind in the directory the test ran in
  for (const char* bad : {"", "pipedem-packing 2\n", "pipedem-packing 1\nbox 0 0 0 1 1\n", "pipedem-packing 1\nbox 0 0 0 1 1 -1\ncount 0\n",
                          "pipedem-packing 1\nbox 0 0 0 1 1 1\ncount 2\n0 0 0 0.1 1 0\n",
                          "pipedem-packing 1\nbox 0 0 0 1 1 1\ncount 1\n0 0 nan 0.1 1 0\n",
                          "pipedem-packing 1\nbox 0 0 0 1 1 1\ncount 1\n0 0 0 -0.1 1 0\n",
                          "pipedem-packing 1\nbox 0 0 0 1 1 1\ncount 1\n0 0 0 0.1 1 70000\n",
                          "pipedem-packing 1\nbox 0 0 0 1 1 1\ncount -3\n"}) {
    std::istringstream in(bad);
    CHECK_THROWS_AS(dem::parse_packing(in), input_error);
  }
  std::istringstream ok("pipedem-packing 1\n# a comment\nbox 0 0 0 1 1 1\ncount 1\n0.5 0.5 0.5 0.1 2.5 1\n");
  CHECK(dem::parse_packing(ok).particles.mass_kg[0] == 2.5);
}

using Settling = dem::Soil<contact::LinearSpringDashpot, none, integrate::LocalDamping<>>;

void configure(Settling& soil) {
  soil.law = {.normal_stiffness_npm = 2e4, .tangential_stiffness_npm = 5e3, .normal_damping_per_mass_ps = 100.0,
              .friction_coefficient = 0.5, .no_tension = true};
  soil.integrator.coefficient = 0.3;
  soil.warn = [](const std::string&) {};
}

using Rolled = dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::LocalDamping<>>;

/// The largest distance between the particles of equal id in a and b [m].
double largest_gap_by_id(const dem::ParticleSet& a, const dem::ParticleSet& b, const std::vector<pipedem::id_t>& id_in_b_of_a) {
  std::vector<Eigen::Index> at(static_cast<std::size_t>(*std::max_element(b.id.begin(), b.id.end())) + 1);
  for (std::size_t k = 0; k < b.size(); ++k) at[b.id[k]] = static_cast<Eigen::Index>(k);
  double gap = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    gap = std::max(gap, (a.position_m.col(static_cast<Eigen::Index>(k)) - b.position_m.col(at[id_in_b_of_a[a.id[k]]])).norm());
  return gap;
}

TEST_CASE("a bed handed on with its contact springs, in memory or through its packing file, goes on as the soil it came from") {
  // The reference is the soil itself going on. A soil built on its particles and given its springs
  // (particle pairs by id, wall contacts by their walls' planes, here with the walls in another
  // order) must go on the same; one built without them lets go of its friction and rolling springs.
  Rolled soil;
  soil.law = {.normal_stiffness_npm = 2e4, .tangential_stiffness_npm = 5e3, .friction_coefficient = 0.5, .no_tension = true};
  soil.rolling = {.stiffness_coefficient = 1.0, .moment_coefficient = 0.1};
  soil.integrator.coefficient = 0.3;
  soil.warn = [](const std::string&) {};
  const Vec3 lo(0, 0, 0), hi(0.05, 0.05, 0.2);
  soil.walls = walls::box(lo, hi, 0b011111);
  dem::CloudSettings s{.lo_m = lo, .hi_m = hi, .solid_fraction = 0.2, .seed = 5};
  dem::random_cloud(soil.particles, dem::SizeDistribution::uniform_diameter(0.006, 0.01), s);
  dem::settle(soil, {.max_time_s = 0.6, .kinetic_energy_ratio = 1e-6, .unbalanced_force_ratio = 0.01});
  // at rest: the velocities zeroed, and the soil's forces evaluated again on them (its springs kept)
  soil.particles.velocity_mps.setZero();
  soil.particles.spin_radps.setZero();
  soil.particles_changed();
  const dem::ContactSprings springs = soil.contact_springs();
  REQUIRE(springs.pairs.size() > soil.particles.size());  // a bed: about two or more per grain
  REQUIRE(springs.walls.size() > 20);
  const auto handed_on = [&](const dem::ParticleSet& p, const dem::ContactSprings* with) {
    Rolled b;
    b.law = soil.law;
    b.rolling = soil.rolling;
    b.integrator = soil.integrator;
    b.warn = soil.warn;
    b.walls.assign(soil.walls.rbegin(), soil.walls.rend());
    b.particles = p;
    if (with) b.adopt_contact_springs(*with);
    return b;
  };
  // through the file: ids become rows (the soil's indices when saved), the pairs' orientation with them
  const std::string path = "packing_springs.txt";
  dem::save_packing(path, soil.particles, lo, hi, springs);
  const dem::Packing file = dem::load_packing(path);
  std::remove(path.c_str());
  CHECK(file.springs.pairs.size() == springs.pairs.size());
  CHECK(file.springs.walls.size() == springs.walls.size());
  std::vector<pipedem::id_t> same(soil.particles.size() + 1000), row_of_id(same.size());
  for (std::size_t k = 0; k < same.size(); ++k) same[k] = static_cast<pipedem::id_t>(k);
  for (std::size_t k = 0; k < soil.particles.size(); ++k) row_of_id[soil.particles.id[k]] = static_cast<pipedem::id_t>(k);

  Rolled given = handed_on(soil.particles, &springs), read = handed_on(file.particles, &file.springs), without = handed_on(soil.particles, nullptr);
  for (int k = 0; k < 1000; ++k) soil.step(), given.step(), read.step(), without.step();
  const double r_min = 0.003;
  const double gap_given = largest_gap_by_id(soil.particles, given.particles, same);
  const double gap_read = largest_gap_by_id(soil.particles, read.particles, row_of_id);
  const double gap_without = largest_gap_by_id(soil.particles, without.particles, same);
  MESSAGE("after 1000 steps, the largest distance from the soil's own grains: with its springs ", gap_given, " m, through its file ",
          gap_read, " m, without them ", gap_without, " m");
  CHECK(gap_given < 1e-9 * r_min);
  CHECK(gap_read < 1e-9 * r_min);
  CHECK(gap_without > 1e-4 * r_min);  // the control: the springs matter in this bed
}

TEST_CASE("an adopted wall spring goes to the part of a cut wall under its particle; a malformed springs section is refused") {
  dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce> soil;
  soil.law = {.normal_stiffness_npm = 2e4, .tangential_stiffness_npm = 5e3, .friction_coefficient = 0.5};
  // the floor z = 0 in two parts, x < 0.5 and x > 0.5 (a fault's cut), and a wall elsewhere
  soil.walls = {walls::Wall::plane(Vec3(0, 0, 1), Vec3(0, 0, -1)),
                walls::Wall::rectangle(Vec3(0.25, 0.5, 0), Vec3::UnitZ(), Vec3::UnitX(), 0.25, 0.5),
                walls::Wall::rectangle(Vec3(0.75, 0.5, 0), Vec3::UnitZ(), Vec3::UnitX(), 0.25, 0.5)};
  soil.particles.add(Vec3(0.75, 0.5, 0.0099), 0.01, 2650.0);
  soil.particles.add(Vec3(0.2, 0.5, 0.0099), 0.01, 2650.0);
  dem::ContactSprings springs;
  springs.walls = {{0, Vec3::UnitZ(), Vec3(0.1, 0.2, 0.0), Vec3(1e-6, 2e-6, 0), Vec3::Zero()},
                   {1, Vec3::UnitZ(), Vec3(0.9, 0.2, 0.0), Vec3(3e-6, 0, 0), Vec3::Zero()},
                   {1, Vec3::UnitZ(), Vec3(0.0, 0.0, 0.5), Vec3(5e-6, 0, 0), Vec3::Zero()}};  // no wall in that plane
  soil.adopt_contact_springs(springs);
  soil.prepare();
  const auto& w = soil.wall_contacts();
  std::map<std::pair<index_t, index_t>, Vec3> spring_of;
  for (std::size_t q = 0; q < w.size(); ++q) spring_of[{soil.particles.id[w.pairs[q].i], w.pairs[q].j}] = w.history[q].spring_m;
  REQUIRE(spring_of.count({0, 2}) == 1);
  REQUIRE(spring_of.count({1, 1}) == 1);
  CHECK(spring_of[{0, 2}] == Vec3(1e-6, 2e-6, 0));  // at rest: the increment v_t dt is zero
  CHECK(spring_of[{1, 1}] == Vec3(3e-6, 0, 0));
  for (const char* bad : {"pipedem-packing 2\nbox 0 0 0 1 1 1\ncount 2\n0 0 0 0.1 1 0\n1 0 0 0.1 1 0\n",  // no contacts section
                          "pipedem-packing 2\nbox 0 0 0 1 1 1\ncount 2\n0 0 0 0.1 1 0\n1 0 0 0.1 1 0\ncontacts 1\n1 0 0 0 0 0 0 0\nwall_contacts 0\n",
                          "pipedem-packing 2\nbox 0 0 0 1 1 1\ncount 2\n0 0 0 0.1 1 0\n1 0 0 0.1 1 0\ncontacts 1\n0 2 0 0 0 0 0 0\nwall_contacts 0\n",
                          "pipedem-packing 2\nbox 0 0 0 1 1 1\ncount 2\n0 0 0 0.1 1 0\n1 0 0 0.1 1 0\ncontacts 1\n0 1 nan 0 0 0 0 0\nwall_contacts 0\n",
                          "pipedem-packing 2\nbox 0 0 0 1 1 1\ncount 2\n0 0 0 0.1 1 0\n1 0 0 0.1 1 0\ncontacts 0\nwall_contacts 1\n0 0 0 2 0 0 0 0 0 0 0 0 0\n"}) {
    std::istringstream in(bad);
    CHECK_THROWS_AS(dem::parse_packing(in), input_error);
  }
  std::istringstream ok("pipedem-packing 2\nbox 0 0 0 1 1 1\ncount 2\n0 0 0 0.1 1 0\n1 0 0 0.1 1 0\ncontacts 1\n0 1 1 2 3 4 5 6\nwall_contacts 1\n1 0 0 1 0 0 0 7 8 9 0 0 0\n");
  const auto p = dem::parse_packing(ok);
  REQUIRE(p.springs.pairs.size() == 1);
  CHECK(p.springs.pairs[0].b == 1);
  CHECK(p.springs.pairs[0].rolling_rad == Vec3(4, 5, 6));
  REQUIRE(p.springs.walls.size() == 1);
  CHECK(p.springs.walls[0].spring_m == Vec3(7, 8, 9));
}

TEST_CASE("deposition comes to rest at the porosity of a random loose packing" * doctest::test_suite("slow")) {
  // Monodisperse frictional spheres poured and settled: random loose packing, porosity
  // 0.40-0.45 (Onoda and Liniger 1990: 0.445 at vanishing gravity; Scott 1960: 0.39-0.40 poured).
  Settling soil;
  configure(soil);
  const Vec3 lo(0, 0, 0), hi(0.12, 0.12, 0.4);
  soil.walls = walls::box(lo, hi, 0b011111);
  dem::CloudSettings s{.lo_m = lo, .hi_m = hi, .solid_fraction = 0.2};
  dem::random_cloud(soil.particles, dem::SizeDistribution::monodisperse(0.01), s);
  const auto report = dem::settle(soil, {.max_time_s = 3.0, .kinetic_energy_ratio = 1e-5, .unbalanced_force_ratio = 0.02});
  CHECK(report.converged);
  const double top = dem::surface_height_m(soil.particles, 0, 0.12, 0, 0.12);
  // a sample away from walls and surface (wall layers are looser)
  const double n = dem::porosity(soil.particles, Vec3(0.02, 0.02, 0.02), Vec3(0.10, 0.10, top - 0.02));
  MESSAGE("settled in ", report.time_s, " s: porosity ", n, ", coordination ", dem::coordination_number(soil));
  CHECK(n > 0.36);
  CHECK(n < 0.45);
  CHECK(dem::coordination_number(soil) > 4.0);  // a frictional packing at rest: about 4.5-6
  CHECK(dem::coordination_number(soil) < 7.0);
}

TEST_CASE("radius expansion reaches the target porosity in a closed box") {
  Settling soil;
  configure(soil);
  soil.law.friction_coefficient = 0.0;
  const Vec3 lo(0, 0, 0), hi(0.08, 0.08, 0.08);
  soil.walls = walls::box(lo, hi);
  dem::CloudSettings s{.lo_m = lo, .hi_m = hi, .solid_fraction = 0.25};
  dem::random_cloud(soil.particles, dem::SizeDistribution::uniform_diameter(0.008, 0.012), s);
  const double n = dem::expand_radii(soil, lo, hi, {.target_porosity = 0.41, .stages = 10, .steps_per_stage = 300});
  // the solid volume is the target's; overlaps and the walls' clipping move the box porosity by
  // less than 0.01
  MESSAGE("radius expansion: box porosity ", n);
  CHECK(n == doctest::Approx(0.41).epsilon(0.025));
  double v = 0;
  for (std::size_t i = 0; i < soil.particles.size(); ++i) v += 4.0 / 3.0 * pi * std::pow(soil.particles.radius_m[static_cast<Eigen::Index>(i)], 3);
  CHECK(1.0 - v / (hi - lo).prod() == doctest::Approx(0.41).epsilon(1e-9));
  CHECK(soil.gravity_mps2.norm() == doctest::Approx(9.81).epsilon(0.01));
  CHECK_THROWS_AS(dem::expand_radii(soil, lo, hi, {.target_porosity = 0.2}), input_error);
}

TEST_CASE("a stop signal ends deposition and radius expansion early") {
  // the flag as the signal handler sets it (io/stop_signal.hpp; the handlers are tested in tests/io)
  Settling soil;
  configure(soil);
  const Vec3 lo(0, 0, 0), hi(0.08, 0.08, 0.08);
  soil.walls = walls::box(lo, hi);
  dem::CloudSettings s{.lo_m = lo, .hi_m = hi, .solid_fraction = 0.25};
  dem::random_cloud(soil.particles, dem::SizeDistribution::uniform_diameter(0.008, 0.012), s);
  auto solid = [&] {
    double v = 0;
    for (std::size_t i = 0; i < soil.particles.size(); ++i) v += std::pow(soil.particles.radius_m[static_cast<Eigen::Index>(i)], 3);
    return 4.0 / 3.0 * pi * v;
  };
  const double start = solid(), target = (1.0 - 0.41) * (hi - lo).prod();
  io::detail::stop_signal_received = SIGINT;
  const auto r = dem::settle(soil, {.max_time_s = 3.0, .check_every = 50});
  const double n = dem::expand_radii(soil, lo, hi, {.target_porosity = 0.41, .stages = 10, .steps_per_stage = 30});
  io::clear_stop_signal();
  CHECK(r.stopped);
  CHECK_FALSE(r.converged);
  CHECK(r.steps == 50);  // at the first check
  CHECK(soil.step_count() == 50 + 30);  // the first stage of the growth, no relaxation rounds
  CHECK(solid() == doctest::Approx(start + (target - start) / 10).epsilon(1e-9));
  CHECK(n > 0.41);
  CHECK(soil.gravity_mps2.norm() == doctest::Approx(9.81).epsilon(0.01));  // restored
  const auto again = dem::settle(soil, {.max_time_s = 0.01, .check_every = 50});  // the flag cleared: to the end
  CHECK_FALSE(again.stopped);
  CHECK(again.time_s >= 0.01);
}

TEST_CASE("a deposition stopped at a check and resumed from a soil checkpoint ends as the uninterrupted one") {
  const auto path = std::filesystem::temp_directory_path() / "pipedem_pour_checkpoint.bin";
  const dem::SettleCriteria c{.max_time_s = 0.15, .kinetic_energy_ratio = 1e-9, .check_every = 50};
  auto pour = [] {  // the scene as the code builds it: the same cloud each time
    Settling soil;
    configure(soil);
    const Vec3 lo(0, 0, 0), hi(0.08, 0.08, 0.16);
    soil.walls = walls::box(lo, hi, 0b011111);
    dem::CloudSettings s{.lo_m = lo, .hi_m = hi, .solid_fraction = 0.2};
    dem::random_cloud(soil.particles, dem::SizeDistribution::uniform_diameter(0.008, 0.012), s);
    return soil;
  };
  Settling whole = pour();
  const auto reference = dem::settle(whole, c);
  // stopped at the fifth check, as a stop signal stops it; the checkpoint written after the return
  Settling first = pour();
  int checks = 0;
  const auto stopped = dem::settle(first, c, [&] { first.step(); }, [&](const dem::SettleReport&) {
    if (++checks == 5) io::detail::stop_signal_received = SIGTERM;
  });
  io::clear_stop_signal();
  REQUIRE(stopped.stopped);
  REQUIRE(stopped.steps == 250);
  dem::save_checkpoint(first, path, [&](io::StateWriter& w) { w(stopped); });
  CHECK(dem::is_soil_checkpoint(path));
  // a scene built afresh, its state and the report read back
  Settling resumed = pour();
  dem::SettleReport from;
  dem::load_checkpoint(resumed, path, [&](io::StateReader& r) { r(from); });
  CHECK(resumed.step_count() == 250);
  const auto rest = dem::settle(resumed, c, [&] { resumed.step(); }, [](const dem::SettleReport&) {}, from);
  CHECK_FALSE(rest.stopped);
  CHECK(rest.steps == reference.steps);
  CHECK(rest.time_s == reference.time_s);
  CHECK(rest.kinetic_energy_ratio == reference.kinetic_energy_ratio);
  CHECK(resumed.step_count() == whole.step_count());
  // sliding contacts carry their springs through the checkpoint: every bit of every grain the same
  std::size_t springs = 0;
  for (const auto& h : whole.particle_contacts().history) springs += h.spring_m.squaredNorm() > 0.0;
  CHECK(springs > 20);
  CHECK((resumed.particles.position_m.array() == whole.particles.position_m.array()).all());
  CHECK((resumed.particles.velocity_mps.array() == whole.particles.velocity_mps.array()).all());
  CHECK((resumed.particles.spin_radps.array() == whole.particles.spin_radps.array()).all());
  // without the report the time would restart: the settling runs max_time_s again
  Settling restarted = pour();
  dem::load_checkpoint(restarted, path, [&](io::StateReader& r) { r(from); });
  CHECK(dem::settle(restarted, c).steps == reference.steps);  // counted afresh: as many more steps
  CHECK(restarted.step_count() == 250 + reference.steps);
  // a file of another kind, or of another soil type, is refused
  {
    std::ofstream f(path, std::ios::binary);
    f << "pipedem-checkpoint 1\n";
  }
  CHECK_FALSE(dem::is_soil_checkpoint(path));
  CHECK_THROWS_AS(dem::load_checkpoint(resumed, path, [](io::StateReader&) {}), input_error);
  dem::save_checkpoint(first, path, [](io::StateWriter&) {});
  dem::Soil<contact::LinearSpringDashpot> other;
  CHECK_THROWS_WITH_AS(dem::load_checkpoint(other, path, [](io::StateReader&) {}), doctest::Contains("same composed type"), input_error);
  std::filesystem::remove(path);
}

TEST_CASE("a radius expansion stopped after a stage or a round and resumed from a soil checkpoint ends as the uninterrupted one") {
  const auto path = std::filesystem::temp_directory_path() / "pipedem_expansion_checkpoint.bin";
  const Vec3 lo(0, 0, 0), hi(0.08, 0.08, 0.08);
  const dem::ExpansionSettings e{.target_porosity = 0.45, .stages = 6, .steps_per_stage = 40, .final_relaxations = 3};
  auto cloud = [&] {
    Settling soil;
    configure(soil);
    soil.law.friction_coefficient = 0.0;
    soil.walls = walls::box(lo, hi);
    dem::CloudSettings s{.lo_m = lo, .hi_m = hi, .solid_fraction = 0.25};
    dem::random_cloud(soil.particles, dem::SizeDistribution::uniform_diameter(0.008, 0.012), s);
    return soil;
  };
  Settling whole = cloud();
  const double n_whole = dem::expand_radii(whole, lo, hi, e);
  // stopped after the 4th stage, then after the 2nd round (the flag raised one end before: the
  // expansion looks at it as each stage or round ends)
  for (const int stop_after : {3, 7}) {
    CAPTURE(stop_after);
    Settling first = cloud();
    dem::ExpansionProgress last;
    int ends = 0;
    dem::expand_radii(first, lo, hi, e, [&] { first.step(); }, [&](const dem::ExpansionProgress& p) {
      last = p;
      if (++ends == stop_after) io::detail::stop_signal_received = SIGINT;
    });
    io::clear_stop_signal();
    REQUIRE(last.stopped);
    CHECK(last.stages_done == std::min(stop_after + 1, 6));
    CHECK(last.rounds_done == std::max(stop_after + 1 - 6, 0));
    dem::save_checkpoint(first, path, [&](io::StateWriter& w) { w(last); });
    Settling resumed = cloud();
    dem::ExpansionProgress from;
    dem::load_checkpoint(resumed, path, [&](io::StateReader& r) { r(from); });
    const double n = dem::expand_radii(resumed, lo, hi, e, [&] { resumed.step(); }, [](const dem::ExpansionProgress&) {}, from);
    CHECK(n == n_whole);
    CHECK(resumed.step_count() == whole.step_count());
    CHECK(resumed.step_count() == 9 * 40);
    CHECK((resumed.particles.radius_m.array() == whole.particles.radius_m.array()).all());
    CHECK((resumed.particles.position_m.array() == whole.particles.position_m.array()).all());
    CHECK((resumed.particles.velocity_mps.array() == whole.particles.velocity_mps.array()).all());
    CHECK(resumed.gravity_mps2 == whole.gravity_mps2);
  }
  std::filesystem::remove(path);
}

}  // namespace packing_test
