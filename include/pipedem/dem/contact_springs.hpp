#pragma once
/// \file
/// \brief A bed's contact springs apart from any soil type: what a packing keeps so that a soil
/// built on it starts with the springs that held it at rest (dem::Soil::contact_springs and
/// adopt_contact_springs, dem::save_packing). Without them every contact of a bed read back starts
/// with no tangential force, the grains that friction held slip, and a bed at rest sets itself
/// moving (docs/reverse_fault.md, "The start").
#include <vector>

#include "pipedem/core/types.hpp"

namespace pipedem::dem {

/// One particle pair's springs: the particles' ids (a < b), the tangential spring's elongation of a
/// against b [m] and the rolling spring's angle [rad] (zero without a rolling model).
struct PairSpring {
  id_t a = 0, b = 0;
  Vec3 spring_m = Vec3::Zero(), rolling_rad = Vec3::Zero();
};

/// One particle-wall contact's springs, its wall by its plane: the unit normal into the soil and a
/// point of the plane (a wall cut into parts, a faulted floor, keeps each contact on the part under
/// its particle).
struct WallSpring {
  id_t particle = 0;
  Vec3 wall_normal = Vec3::UnitZ(), wall_point_m = Vec3::Zero();
  Vec3 spring_m = Vec3::Zero(), rolling_rad = Vec3::Zero();
};

struct ContactSprings {
  std::vector<PairSpring> pairs;
  std::vector<WallSpring> walls;
  bool empty() const { return pairs.empty() && walls.empty(); }
};

/// A contact history's rolling angle [rad]: zero for one without (no rolling model). For the
/// soil's and the pipe contacts' histories alike (a tangential spring_m, a rolling member).
template <class History>
Vec3 rolling_angle_of(const History& h) {
  if constexpr (requires { h.rolling.angle_rad; }) return h.rolling.angle_rad;
  else return Vec3::Zero();
}
/// Set a history's rolling angle [rad], where it keeps one.
template <class History>
void set_rolling_angle(History& h, [[maybe_unused]] const Vec3& angle_rad) {
  if constexpr (requires { h.rolling.angle_rad; }) h.rolling.angle_rad = angle_rad;
}
/// Whether a history holds a spring worth carrying to another scene.
template <class History>
bool holds_springs(const History& h) {
  return h.spring_m.squaredNorm() > 0.0 || rolling_angle_of(h).squaredNorm() > 0.0;
}

}  // namespace pipedem::dem
