// Walls: finite parts touch at faces, edges and corners; split parts move on their own; a
// periodic axis is seen through by a collision exactly as open space.
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

namespace walls_test {
using namespace pipedem;

TEST_CASE("a rectangular part: overlap over the face, at an edge, none behind it") {
  const auto w = walls::Wall::rectangle(Vec3(0, 0, 0), Vec3::UnitZ(), Vec3::UnitX(), 1.0, 0.5);
  CHECK(w.touch(Vec3(0.3, 0.2, 0.009), 0.01).overlap_m == doctest::Approx(0.001));
  CHECK(w.touch(Vec3(0.3, 0.2, 0.009), 0.01).normal == Vec3::UnitZ());
  // beyond the x edge by 0.006 and above the plane by 0.006: distance to the edge 0.006 sqrt(2)
  const auto e = w.touch(Vec3(1.006, 0.0, 0.006), 0.01);
  CHECK(e.overlap_m == doctest::Approx(0.01 - 0.006 * std::sqrt(2.0)));
  CHECK(e.normal.x() == doctest::Approx(std::sqrt(0.5)));
  CHECK(w.touch(Vec3(1.2, 0.0, 0.005), 0.01).overlap_m < 0);    // off the part
  CHECK(w.touch(Vec3(1.005, 0.0, -0.001), 0.01).overlap_m < 0); // behind an edge
}

TEST_CASE("a box: six inward faces; a sphere in a corner touches three") {
  const auto faces = walls::box(Vec3::Zero(), Vec3(1, 2, 3));
  REQUIRE(faces.size() == 6);
  int touching = 0;
  for (const auto& f : faces) touching += f.touch(Vec3(0.005, 0.005, 0.005), 0.01).overlap_m > 0;
  CHECK(touching == 3);
  for (const auto& f : faces) CHECK(f.touch(Vec3(0.5, 1, 1.5), 0.01).overlap_m < 0);
}

TEST_CASE("a floor split at a fault trace: the moving half lifts only the sphere on it") {
  using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::VerletCells>;
  S soil;
  soil.law = {.normal_stiffness_npm = 1e5, .normal_damping_nspm = 2.0, .friction_coefficient = 0.5};
  const auto floor = walls::Wall::rectangle(Vec3(0.5, 0, 0), Vec3::UnitZ(), Vec3::UnitX(), 0.5, 0.5);
  const auto halves = walls::split(floor, 0, 0.6);
  CHECK(halves[0].half_u_m == doctest::Approx(0.3));
  CHECK(halves[1].half_u_m == doctest::Approx(0.2));
  CHECK(halves[1].point_m.x() == doctest::Approx(0.8));
  soil.walls = {halves[0], halves[1]};
  soil.walls[1].velocity_mps = Vec3(0, 0, 0.01);  // the +x block rises at 1 cm/s
  soil.particles.add(Vec3(0.3, 0, 0.0099), 0.01, 2500);
  soil.particles.add(Vec3(0.9, 0, 0.0099), 0.01, 2500);
  soil.time_step.time_step_s = 1e-5;
  soil.run(100000);  // 1 s
  const index_t still = soil.index_of(0), lifted = soil.index_of(1);
  CHECK(soil.particles.position_m(2, still) == doctest::Approx(0.01).epsilon(0.01));
  CHECK(soil.particles.position_m(2, lifted) == doctest::Approx(0.01 + 0.01).epsilon(0.01));  // rose 10 mm with it
  CHECK(soil.particles.velocity_mps(2, lifted) == doctest::Approx(0.01).epsilon(0.01));
}

TEST_CASE("a collision across the periodic boundary equals the same collision in open space") {
  auto run = [](bool periodic_image) {
    using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::CellGrid, none,
                        walls::Periodic<1>>;
    S soil;
    soil.law = {.normal_stiffness_npm = 1e5, .tangential_stiffness_npm = 3e4, .normal_damping_nspm = 1.0,
                .friction_coefficient = 0.3};
    soil.gravity_mps2.setZero();
    soil.periodic = {0.0, 0.2};
    const double y0 = periodic_image ? 0.195 : 0.09, y1 = periodic_image ? 0.02 : 0.115;  // 25 mm apart both ways
    soil.particles.add(Vec3(0, y0, 0), 0.01, 2500, Vec3(0.0, 0.1, 0.003));
    soil.particles.add(Vec3(0.002, y1, 0), 0.01, 2500, Vec3(0, -0.1, 0));
    soil.time_step.time_step_s = 1e-5;
    soil.run(5000);
    Mat3X v(3, 2);
    for (id_t k = 0; k < 2; ++k) v.col(k) = soil.particles.velocity_mps.col(soil.index_of(k));
    return v;
  };
  const Mat3X open = run(false), across = run(true);
  CHECK(open(1, 0) < 0.0);  // they did collide and bounce
  CHECK((open - across).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("a floor part moving along the periodic axis carries a sphere across the periodic face") {
  // the floor of a periodic box, moving along the axis at 5 cm/s (paper 001's basement halves):
  // without end along the axis, it holds a sphere that rolls with it through the periodic face
  // and one behind it that a finite floor would have left at the face
  using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::VerletCells, none, walls::Periodic<1>>;
  S soil;
  soil.law = {.normal_stiffness_npm = 1e4, .tangential_stiffness_npm = 3e3, .normal_damping_nspm = 0.5, .tangential_damping_nspm = 0.2,
              .friction_coefficient = 0.5};
  soil.periodic = {-0.1, 0.1};
  soil.walls = walls::box(Vec3(0, -0.1, 0), Vec3(0.2, 0.1, 0.2), 1u << walls::z_low);
  soil.walls[0].velocity_mps = Vec3(0, 0.05, 0);
  soil.particles.add(Vec3(0.05, 0.09, 0.0099), 0.01, 2500);
  soil.particles.add(Vec3(0.15, -0.095, 0.0099), 0.01, 2500);
  soil.time_step.time_step_s = 2e-5;
  soil.run(200000);  // 4 s: the floor moves 0.2 m, a whole period
  for (id_t k = 0; k < 2; ++k) {
    const index_t i = soil.index_of(k);
    // at rest on the floor (the weight on k = 1e4 N/m sinks it by m g / k = 1.0e-5 m)
    CHECK(soil.particles.position_m(2, i) == doctest::Approx(0.01 - 1.03e-5).epsilon(1e-4));
    // in the floor's frame the sphere starts sliding back at v_f; friction keeps its angular
    // momentum about the contact, m v_f R = (m R^2 + 2/5 m R^2) w, so it ends rolling back at
    // 5/7 v_f: 2/7 v_f forward in the lab
    CHECK(soil.particles.velocity_mps(1, i) == doctest::Approx(2.0 / 7.0 * 0.05).epsilon(0.01));
  }
}
}  // namespace walls_test
