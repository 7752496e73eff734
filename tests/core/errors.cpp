// The user-facing errors: what they say.
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

namespace core_test {
using namespace pipedem;

TEST_CASE("input_error names the field, the value and the allowed range") {
  const input_error e("wall.half_u_m", -2.5, "> 0");
  CHECK(std::string(e.what()) == "wall.half_u_m = -2.5 is invalid; allowed: > 0");
  CHECK(e.field() == "wall.half_u_m");
  CHECK_THROWS_WITH_AS(check::in_range("dip_deg", 95.0, 1e-9, 90.0, "(0, 90] deg"),
                       "dip_deg = 95 is invalid; allowed: (0, 90] deg", input_error);
  CHECK_THROWS_AS(check::positive("x", std::nan("")), input_error);
  CHECK_THROWS_AS(check::non_negative("x", std::numeric_limits<double>::infinity()), input_error);
}

TEST_CASE("instability_error names step, time and entity") {
  const instability_error e(120, 0.0024, "particle id 7", "position is NaN");
  CHECK(std::string(e.what()) == "unstable at step 120, t = 0.0024 s, particle id 7: position is NaN");
  CHECK(e.step() == 120);
}

TEST_CASE("particle set: solid-sphere mass and inertia, permanent ids across a reordering") {
  dem::ParticleSet p;
  p.add(Vec3::Zero(), 0.01, 2500);
  p.add(Vec3::UnitX(), 0.02, 1000);
  CHECK(p.mass_kg[0] == doctest::Approx(2500 * 4.0 / 3.0 * pi * 1e-6));
  CHECK(p.inertia_kgm2[1] == doctest::Approx(0.4 * p.mass_kg[1] * 4e-4));
  p.permute({1, 0});
  CHECK(p.id[0] == 1);
  CHECK(p.radius_m[p.index_of(1)] == 0.02);
  CHECK(p.position_m.col(p.index_of(1)) == Vec3::UnitX());
}
}  // namespace core_test
