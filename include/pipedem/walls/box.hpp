#pragma once
/// \file
/// \brief An axis-aligned box as six wall parts, and the splitting of a part into moving pieces.
#include <array>
#include <string_view>
#include <vector>

#include "pipedem/walls/wall.hpp"

namespace pipedem::walls {

/// Faces of an axis-aligned box, in this order (bit k of a mask selects face k).
enum Face : unsigned { x_low = 0, x_high, y_low, y_high, z_low, z_high };

/// \brief The inward-facing walls of the box [lo, hi], finite parts of the six face planes. `mask`
/// selects faces by bit (0b011111 = all but the top). A periodic axis has no walls across it.
inline std::vector<Wall> box(const Vec3& lo, const Vec3& hi, unsigned mask = 0b111111) {
  for (int k = 0; k < 3; ++k)
    if (!(hi[k] > lo[k])) throw input_error("box.hi_m - box.lo_m", hi[k] - lo[k], "> 0 along every axis");
  std::vector<Wall> w;
  const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  for (unsigned f = 0; f < 6; ++f) {
    if (!(mask & (1u << f))) continue;
    const int axis = static_cast<int>(f / 2);
    const bool high = f % 2;
    Vec3 n = Vec3::Zero();
    n[axis] = high ? -1.0 : 1.0;
    Vec3 p = c;
    p[axis] = high ? hi[axis] : lo[axis];
    const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    Vec3 u = Vec3::Zero();
    u[ua] = 1.0;
    // Slightly larger than the box so that the edges between faces are covered.
    w.push_back(Wall::rectangle(p, n, u, h[ua] * (1.0 + 1e-9), h[va] * (1.0 + 1e-9)));
  }
  return w;
}

/// \brief Split a rectangular part into the pieces below and above `at_m` along the world axis
/// `axis` (which must lie in the part's plane), e.g. a floor cut by a fault trace.
inline std::array<Wall, 2> split(const Wall& part, int axis, double at_m) {
  Vec3 e = Vec3::Zero();
  e[axis] = 1.0;
  const bool along_u = std::abs(part.u_axis.dot(e)) > 0.999;
  const bool along_v = std::abs(part.v_axis.dot(e)) > 0.999;
  if (!along_u && !along_v) throw input_error("split.axis", axis, "an axis in the plane of the part");
  const Vec3 dir = along_u ? part.u_axis : part.v_axis;
  const double half = along_u ? part.half_u_m : part.half_v_m;
  const double s = (at_m - part.point_m[axis]) / dir[axis];  // cut position along dir
  if (!(s > -half && s < half)) throw input_error("split.at_m", at_m, "strictly inside the part");
  std::array<Wall, 2> out{part, part};
  const double s_lo = 0.5 * (-half + s), s_hi = 0.5 * (s + half);
  out[0].point_m = part.point_m + s_lo * dir;
  out[1].point_m = part.point_m + s_hi * dir;
  (along_u ? out[0].half_u_m : out[0].half_v_m) = 0.5 * (s + half);
  (along_u ? out[1].half_u_m : out[1].half_v_m) = 0.5 * (half - s);
  if (dir[axis] < 0) std::swap(out[0], out[1]);
  return out;
}

}  // namespace pipedem::walls
