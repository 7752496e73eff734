// Ground movements: the conventions of ARCHITECTURE.md (directions, blocks, signs), the ramps,
// the container parts, and bad input.
#include <doctest/doctest.h>

#include <pipedem/ground.hpp>

namespace ground_test {
using namespace pipedem;
using namespace pipedem::ground;

TEST_CASE("reverse and normal dip-slip: the hanging wall moves up or down the dip, the foot wall stays") {
  DipSlip reverse{7.0, -0.6, 45.0, Sense::reverse, {0.5, 0.3}};
  const double c = std::sqrt(0.5);
  // hanging wall at the pipe depth is the +x side; after 0.6 s the full 0.3 m
  CHECK((reverse.displacement_m(Vec3(8, 0, -0.6), 0.6) - 0.3 * Vec3(-c, 0, c)).norm() < 1e-12);
  CHECK(reverse.displacement_m(Vec3(6, 0, -0.6), 0.6).norm() == 0.0);
  CHECK((reverse.displacement_m(Vec3(8, 0, -0.6), 0.2) - 0.1 * Vec3(-c, 0, c)).norm() < 1e-12);  // ramp
  // the plane dips toward +x: 0.4 m deeper it lies 0.4 m further right
  CHECK(reverse.side_m(Vec3(7.3, 0, -1.0)) < 0.0);
  CHECK(reverse.side_m(Vec3(7.5, 0, -1.0)) > 0.0);
  CHECK(reverse.trace_x_m(-1.0) == doctest::Approx(7.4));
  DipSlip normal = reverse;
  normal.sense = Sense::normal;
  CHECK((normal.displacement_m(Vec3(8, 0, -0.6), 1.0) - 0.3 * Vec3(c, 0, -c)).norm() < 1e-12);
  CHECK(normal.velocity_mps(Vec3(8, 0, -0.6), 0.1).norm() == doctest::Approx(0.5));
  CHECK(normal.velocity_mps(Vec3(8, 0, -0.6), 0.7).norm() == 0.0);  // finished
  CHECK(reverse.duration_s() == doctest::Approx(0.6));
}

TEST_CASE("vertical dislocation lifts the +x block; strike-slip moves the halves along the trace") {
  VerticalDislocation v{7.0, {0.5, 0.3}};
  CHECK((v.displacement_m(Vec3(7.1, 0, -0.5), 1.0) - Vec3(0, 0, 0.3)).norm() < 1e-12);
  CHECK(v.displacement_m(Vec3(6.9, 0, -0.5), 1.0).norm() == 0.0);
  StrikeSlip s{0.4, 90.0, {0.1, 0.2}, MovingBlock::both};  // paper 001: halves at 5 cm/s each
  CHECK((s.displacement_m(Vec3(0.6, 0, 0), 2.0) - Vec3(0, 0.1, 0)).norm() < 1e-12);
  CHECK((s.displacement_m(Vec3(0.2, 0, 0), 2.0) - Vec3(0, -0.1, 0)).norm() < 1e-12);
  CHECK(s.velocity_mps(Vec3(0.6, 0, 0), 1.0).y() == doctest::Approx(0.05));
  StrikeSlip oblique{0.0, 60.0, {1.0, 1.0}, MovingBlock::plus_x};
  // beta < 90 deg stretches the pipe: the +x block moves along +x too
  CHECK(oblique.displacement_m(Vec3(1, 0, 0), 1.0).x() == doctest::Approx(0.5));
}

TEST_CASE("settlement follows paper 003's fits; a landslide moves its zone across the pipe") {
  const auto w50 = FourierProfile::paper003_50mm(0.75), w25 = FourierProfile::paper003_25mm(0.75);
  CHECK(w50(0.75) == doctest::Approx(0.04925).epsilon(1e-3));  // REFERENCES.md: W(0) = 49.25 mm
  CHECK(w25(0.75) == doctest::Approx(0.02487).epsilon(1e-3));
  CHECK(w50(0.75 + 0.3) == 0.0);  // outside the 500 mm zone
  CHECK(w50(0.75 + 0.2499) >= 0.0);
  Settlement s{w50, 0.5, 1.0, 2.0};
  CHECK(s.displacement_m(Vec3(0.75, 0, 0), 1.0).z() == doctest::Approx(-0.5 * 0.04925).epsilon(1e-3));
  // starting late (a DEM soil settles first): still before the start, halfway, done
  Settlement late = s;
  late.start_s = 0.3;
  CHECK(late.displacement_m(Vec3(0.75, 0, 0), 0.29).z() == 0.0);
  CHECK(late.velocity_mps(Vec3(0.75, 0, 0), 0.29).z() == 0.0);
  CHECK(late.displacement_m(Vec3(0.75, 0, 0), 1.3).z() == doctest::Approx(-0.5 * 0.04925).epsilon(1e-3));
  CHECK(late.velocity_mps(Vec3(0.75, 0, 0), 1.3).z() == doctest::Approx(-0.04925 / 2.0).epsilon(1e-3));
  CHECK(late.amount_m(1.3) == doctest::Approx(0.5 * 0.04925).epsilon(1e-3));  // the deepest point, W(0)
  CHECK(late.duration_s() == doctest::Approx(2.3));
  CHECK(late.velocity_mps(Vec3(0.75, 0, 0), 2.3).z() == 0.0);
  Landslide l{0.5, 1.0, {0.05, 0.1}};
  CHECK(l.displacement_m(Vec3(0.75, 0, 0), 4.0).y() == doctest::Approx(0.1));
  CHECK(l.displacement_m(Vec3(0.25, 0, 0), 4.0).norm() == 0.0);
  AxialMovement a{{0.001, 0.2}};
  CHECK(a.pipe_end_displacement_m(Vec3::Zero(), 50.0).x() == doctest::Approx(0.05));
  CHECK(a.displacement_m(Vec3::Zero(), 50.0).norm() == 0.0);
}

TEST_CASE("container parts: the floor is cut at the fault's trace and each piece moves with its block") {
  DipSlip reverse{7.0, 0.5, 45.0, Sense::reverse, {0.5, 0.3}};
  const auto parts = reverse.container(Vec3(0, 0, 0), Vec3(14, 1, 1));
  int floors = 0;
  for (const auto& p : parts) {
    if (p.name.rfind("floor", 0) != 0) continue;
    ++floors;
    const bool hanging = p.name.find("+x") != std::string::npos;
    CHECK(p.velocity_mps.norm() == doctest::Approx(hanging ? 0.5 : 0.0));
    if (hanging) CHECK(p.velocity_mps.z() > 0.0);
  }
  CHECK(floors == 2);
  // the step the reverse fault opens at the floor: a face in the fault plane moving with the hanging wall
  bool face = false;
  for (const auto& p : parts)
    if (p.name.rfind("fault face", 0) == 0) {
      face = true;
      CHECK(p.velocity_mps.z() > 0.0);
      CHECK(p.wall.reach_behind_m == 0.0);
      CHECK(std::abs(p.wall.normal.dot(Vec3(std::sqrt(0.5), 0, std::sqrt(0.5)))) == doctest::Approx(1.0));
      // a grain resting on the hanging wall's floor just past the trace is behind the face: no contact
      CHECK(p.wall.touch(Vec3(7.6, 0.5, 0.03), 0.02).overlap_m < 0.0);
      // a grain on the foot wall's floor at the trace touches the face once it has risen by 5 cm
      walls::Wall risen = p.wall;
      risen.point_m += 0.05 / std::sqrt(0.5) * reverse.slip_direction() * std::sqrt(0.5);
      CHECK(risen.touch(Vec3(7.47, 0.5, 0.021), 0.02).overlap_m > 0.0);
    }
  CHECK(face);
  // a normal fault's hanging wall drops 0.3 sin 45 below the floor and moves 0.3 cos 45 past the
  // +x end: a grain at that corner, against a side wall, still touches it (the box alone ends at
  // z = 0 and x = 14)
  DipSlip normal = reverse;
  normal.sense = Sense::normal;
  const double drop = 0.3 * std::sqrt(0.5);
  int sides = 0;
  for (const auto& p : normal.container(Vec3(0, 0, 0), Vec3(14, 1, 1)))
    if (p.name.rfind("side wall", 0) == 0) {
      ++sides;
      const double y = p.wall.point_m.y() + 0.01 * p.wall.normal.y();  // 1 cm in front of the wall
      CHECK(p.wall.touch(Vec3(14 + drop - 0.021, y, -drop + 0.021), 0.02).overlap_m > 0.0);
      CHECK(p.wall.touch(Vec3(14 + drop + 0.021, y, 0.5), 0.02).overlap_m < 0.0);  // beyond the travel: none
    }
  CHECK(sides == 2);
  // the floor's cut is at the trace at z = 0: x = 7 + 0.5 / tan 45 = 7.5
  double foot_extent = 0;
  for (const auto& p : parts)
    if (p.name == "floor (-x block)") foot_extent = p.wall.point_m.x() * 2.0;
  CHECK(foot_extent == doctest::Approx(7.5));
  Settlement s{FourierProfile::paper003_50mm(0.75), 0.5, 1.0, 1.0};
  const auto sp = s.container(Vec3(0, 0, 0), Vec3(1.5, 0.5, 0.5));
  CHECK(sp.size() == 4 + 2 + 10 + 11);  // four side and end walls, the floor outside the zone, ten strips, their steps
  // at the full settlement (every part moved for time_to_full_s): strip 2 (0.60-0.65 m) sinks
  // W(0.625) = 35.9 mm, strip 1 (0.55-0.60 m) W(0.575) = 23.6 mm
  const double w1 = s.profile_m(0.575), w2 = s.profile_m(0.625);
  CHECK(w2 - w1 == doctest::Approx(0.0123).epsilon(0.02));
  auto at_end = [&](walls::Wall w, const Vec3& v) {
    w.point_m += v * s.time_to_full_s;
    return w;
  };
  // a grain of radius 6 mm resting on strip 2 against the step at x 0.60, its centre 6.3 mm below
  // strip 1's face: the step face holds it with its own small overlap (1 mm), and strip 1 does not touch it
  const Vec3 grain(0.6 + 0.005, 0.25, -w2 + 0.006);
  double step_overlap = -1, strip1_overlap = -1;
  for (const auto& p : sp) {
    const auto t = at_end(p.wall, p.velocity_mps).touch(grain, 0.006);
    if (p.name.rfind("step face", 0) == 0 && t.overlap_m > 0.0) step_overlap = t.overlap_m;
    if (p.name == "floor strip 1") strip1_overlap = t.overlap_m;
  }
  CHECK(step_overlap == doctest::Approx(0.001).epsilon(1e-6));
  CHECK(strip1_overlap < 0.0);
  // a grain at the bottom of the trough against a side wall (y 0 face) touches it: the box alone ends at z = 0
  bool side = false;
  for (const auto& p : sp)
    if (p.name == "wall" && p.wall.normal.y() > 0.5) side = at_end(p.wall, p.velocity_mps).touch(Vec3(0.75, 0.007, -0.04), 0.008).overlap_m > 0.0;
  CHECK(side);
  CHECK(s.container(Vec3(0, 0, 0), Vec3(1.5, 0.5, 0.5), 0b001111).size() == 4);  // the face mask, not a strip count
  double fastest = 0;
  for (const auto& p : sp) fastest = std::max(fastest, -p.velocity_mps.z());
  CHECK(fastest == doctest::Approx(0.049).epsilon(0.01));  // the central strips sink at ~W(0) per second
}

TEST_CASE("landslide container: the zone's side pieces move across, the floor stays whole") {
  Landslide l{0.5, 1.0, {0.5, 0.1}};
  const auto parts = l.container(Vec3(0, -0.075, 0), Vec3(1.5, 0.075, 0.3));
  CHECK(parts.size() == 2 + 6 + 1);  // two end walls, three pieces per side, the floor
  int moving = 0;
  for (const auto& p : parts) {
    if (p.velocity_mps.norm() > 0.0) {
      ++moving;
      CHECK(p.velocity_mps.y() == doctest::Approx(0.5));
      CHECK(p.wall.point_m.x() == doctest::Approx(0.75));  // the zone's middle
      CHECK(p.wall.reach_behind_m == 0.0);
    }
    if (p.name == "floor") {
      // unbounded: a grain beside the box, where the zone's grains go, still stands on it
      CHECK(p.wall.touch(Vec3(0.75, 0.2, 0.004), 0.005).overlap_m == doctest::Approx(0.001));
      CHECK(p.velocity_mps.norm() == 0.0);
    }
  }
  CHECK(moving == 2);
  // a grain that slumped in behind the moved -y piece is not touched by it
  walls::Wall moved;
  for (const auto& p : parts)
    if (p.velocity_mps.norm() > 0.0 && p.wall.normal.y() > 0.0) moved = p.wall;
  moved.point_m.y() += 0.1;
  CHECK(moved.touch(Vec3(0.75, 0.02, 0.1), 0.005).overlap_m < 0.0);
  CHECK(moved.touch(Vec3(0.75, 0.028, 0.1), 0.005).overlap_m == doctest::Approx(0.002));
}

TEST_CASE("bad ground input names the field") {
  CHECK_THROWS_WITH_AS(DipSlip({0, 0, 0.0, Sense::reverse, {1, 1}}).validate(), doctest::Contains("dip_slip.dip_deg"), input_error);
  CHECK_THROWS_WITH_AS(DipSlip({0, 0, 91.0, Sense::reverse, {1, 1}}).validate(), doctest::Contains("(0, 90]"), input_error);
  CHECK_THROWS_AS(DipSlip({0, 0, 45.0, Sense::reverse, {-1, 1}}).validate(), input_error);
  CHECK_THROWS_WITH_AS(StrikeSlip({0, 180.0, {1, 1}}).validate(), doctest::Contains("crossing_angle"), input_error);
  Settlement nan{[](double) { return std::nan(""); }, 0.0, 1.0, 1.0};
  CHECK_THROWS_WITH_AS(nan.validate(), doctest::Contains("settlement.profile_m"), input_error);
  Settlement up{[](double) { return -0.01; }, 0.0, 1.0, 1.0};
  CHECK_THROWS_WITH_AS(up.validate(), doctest::Contains(">= 0"), input_error);
  CHECK_THROWS_AS(Landslide({1.0, 0.5, {1, 1}}).validate(), input_error);
}

static_assert(check_ground_movement<StrikeSlip>() && check_ground_movement<DipSlip>() &&
              check_ground_movement<VerticalDislocation>() && check_ground_movement<Settlement>() &&
              check_ground_movement<Landslide>() && check_ground_movement<AxialMovement>());
}  // namespace ground_test
