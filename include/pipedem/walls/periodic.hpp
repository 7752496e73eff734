#pragma once
/// \file
/// \brief A periodic axis (paper 001: periodic along the strike): particles leaving one side
/// re-enter at the other, and pairs see each other through the minimum image.
#include <cmath>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"

namespace pipedem::walls {

/// \brief Periodic along world axis `Axis` over [lo_m, hi_m). Put `pipedem::none` in the Soil's
/// periodic slot when no axis is periodic: then there is no wrapping code at all.
template <int Axis>
struct Periodic {
  static_assert(Axis >= 0 && Axis < 3, "Periodic<Axis> needs Axis 0 (x), 1 (y) or 2 (z)");
  static constexpr int axis = Axis;
  double lo_m = 0.0;
  double hi_m = 0.0;

  void validate() const {
    check::finite("periodic.lo_m", lo_m);
    check::finite("periodic.hi_m", hi_m);
    if (!(hi_m > lo_m)) throw input_error("periodic.hi_m", hi_m, "> periodic.lo_m");
  }
  double length_m() const { return hi_m - lo_m; }
  /// \brief Shift a separation vector to its minimum image. Valid for |d| < 1.5 L, which holds
  /// because the soil wraps positions at every rebuild and particles move less than the skin
  /// between rebuilds. (No nearbyint: without SSE4.1 it is a library call, 4x the step's cost.)
  /// The shift is applied as a whole vector: writing the one component in place made the next
  /// packed load of d wait on a store (measured: +57 % on the settle scene).
  PIPEDEM_INLINE void minimum_image(Vec3& d) const {
    const double l = hi_m - lo_m, half = 0.5 * l;
    const double shift = l * (static_cast<double>(d[Axis] > half) - static_cast<double>(d[Axis] < -half));
    d -= shift * Vec3::Unit(Axis);
  }
  /// Bring a coordinate back into [lo, hi).
  double wrap(double x) const {
    const double l = hi_m - lo_m;
    double y = x - l * std::floor((x - lo_m) / l);
    if (y >= hi_m) y -= l;  // round-off at the upper end
    return y;
  }
};

}  // namespace pipedem::walls
