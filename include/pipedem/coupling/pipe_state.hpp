#pragma once
/// \file
/// \brief What the particles see of the pipe: each element a cylinder of radius D/2 around the
/// straight segment between its two current nodes, with the nodes' velocities and spins.
#include <array>
#include <vector>

#include "pipedem/core/types.hpp"

namespace pipedem::coupling {

struct PipeState {
  Mat3X node_position_m;
  Mat3X node_velocity_mps;
  Mat3X node_spin_radps;
  std::vector<std::array<index_t, 2>> elements;
  double radius_m = 0.0;

  std::size_t nodes() const { return static_cast<std::size_t>(node_position_m.cols()); }
  template <class Archive>
  void state(Archive& ar) {
    ar(node_position_m, node_velocity_mps, node_spin_radps, elements, radius_m);
  }
};

/// Where a point lies relative to one element's segment: the parameter s of its projection
/// (unclamped) and the squared distance to the nearest point of the segment.
struct SegmentProjection {
  double s;
  double distance_sq_m2;
};
inline SegmentProjection project(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double s = (x - a).dot(ab) / ab.squaredNorm();
  const double sc = std::clamp(s, 0.0, 1.0);
  return {s, (x - (a + sc * ab)).squaredNorm()};
}

}  // namespace pipedem::coupling
