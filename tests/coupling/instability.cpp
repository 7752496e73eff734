// A run that goes unstable stops with instability_error naming the step, time and particle, after
// the observer has seen (and written) the last finite state; no row it had added is lost.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <pipedem/pipedem.hpp>

namespace instability_test {
using namespace pipedem;

TEST_CASE("a step three times the limit: instability_error while the state is finite, every observed row on disk") {
  // a sphere squeezed between a floor and a ceiling: undamped linear springs, omega dt = 6 where
  // velocity Verlet needs omega dt <= 2, so each bounce throws it back faster (|lambda| = 34)
  using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce>;
  const double r = 0.01, m = 0.01, kn = 1e4;
  S soil;
  soil.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 0.0, .friction_coefficient = 0.0};
  soil.gravity_mps2.setZero();
  soil.particles.add_with_mass(Vec3(0, 0, r), r, m, Vec3::Zero());
  soil.particles.position_m(2, 0) = r - 1e-4;  // pressed into the floor
  soil.walls = {walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ()), walls::Wall::plane(Vec3(0, 0, 2 * r), -Vec3::UnitZ())};
  const double dt = 6.0 / std::sqrt(kn / m);
  soil.time_step.time_step_s = dt;
  soil.time_step.force = true;  // past the set-up check on purpose
  soil.warn = [](const std::string&) {};
  Simulator<S, none, none> sim(soil);

  const auto path = std::filesystem::temp_directory_path() / "pipedem_instability_test.csv";
  std::filesystem::remove(path);
  std::size_t observed = 0;
  double last_t = -1;
  try {
    io::CsvTable table(path, {"time_s", "z_m", "vz_mps"});
    sim.run_until(1.0, [&](const auto& s) {
      table.add({s.time_s(), s.soil.particles.position_m(2, 0), s.soil.particles.velocity_mps(2, 0)});
      ++observed;
      last_t = s.time_s();
    });
    FAIL("no instability_error");
  } catch (const instability_error& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(what.find("particle id 0") != std::string::npos);
    CHECK(what.find("in one step") != std::string::npos);
    CHECK(e.step() == sim.soil.step_count());
    CHECK(e.time_s() == doctest::Approx(e.step() * dt).epsilon(1e-12));
    CHECK(e.step() < 20);                              // the growth is fast: caught within a few bounces
    CHECK(sim.state_is_finite());                      // caught before anything overflowed
    CHECK(last_t == e.time_s());                       // the observer saw the state it stopped in
    CHECK(std::abs(sim.soil.particles.velocity_mps(2, 0)) * dt > 0.5 * r);
  }
  // the table went out of scope while the error unwound: every observed row is in the file
  std::ifstream in(path);
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  CHECK(line == "time_s,z_m,vz_mps");
  std::size_t rows = 0;
  double t = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    char comma;
    double z = 0, v = 0;
    s >> t >> comma >> z >> comma >> v;
    CHECK(std::isfinite(z));
    CHECK(std::isfinite(v));
    ++rows;
  }
  CHECK(rows == observed);
  CHECK(t == doctest::Approx(last_t).epsilon(1e-9));
  std::filesystem::remove(path);
}

TEST_CASE("a particle moving more than half its radius in a step stops the soil; the fraction is a setting") {
  using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce>;
  auto make = [] {
    S s;
    s.law = {.normal_stiffness_npm = 1e4};
    s.gravity_mps2.setZero();
    s.particles.add(Vec3::Zero(), 0.01, 2500);
    s.time_step.time_step_s = 1e-4;
    s.particles.velocity_mps(0, 0) = 0.6 * 0.01 / 1e-4;  // 0.6 r per step
    return s;
  };
  auto s = make();
  CHECK_THROWS_AS(s.step(), instability_error);
  CHECK(s.particles.position_m.allFinite());
  auto relaxed = make();
  relaxed.time_step.runaway_fraction = 1.0;  // a free flight may be allowed to move further
  CHECK_NOTHROW(relaxed.run(10));
  auto bad = make();
  bad.time_step.runaway_fraction = 0.0;
  CHECK_THROWS_WITH_AS(bad.step(), "time_step.runaway_fraction = 0 is invalid; allowed: > 0 (infinity: never stop for it)", input_error);
}
}  // namespace instability_test
