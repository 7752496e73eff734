#pragma once
/// \file
/// \brief What every contact search is told about the space: an optional periodic axis.
#include <cmath>

#include "pipedem/core/types.hpp"

namespace pipedem::search {

/// \brief -1 for no periodic axis, else the axis and its period [lo, hi).
struct SearchDomain {
  int periodic_axis = -1;
  double lo_m = 0.0, hi_m = 0.0;

  /// \brief Separation a - b, shifted to the minimum image along the periodic axis. The
  /// coordinates along that axis must lie within half a period of [lo, hi) (the soil wraps them
  /// before every search), so one compare-and-shift suffices (floor would be a library call).
  Vec3 separation(const Vec3& a, const Vec3& b) const {
    Vec3 d = a - b;
    if (periodic_axis >= 0) {
      const double l = hi_m - lo_m, half = 0.5 * l;
      d[periodic_axis] -= l * (static_cast<double>(d[periodic_axis] > half) - static_cast<double>(d[periodic_axis] < -half));
    }
    return d;
  }
};

/// A candidate pair: particle indices i < j whose surfaces are closer than the search margin.
struct CandidatePair {
  index_t i, j;
  friend bool operator==(const CandidatePair&, const CandidatePair&) = default;
};

}  // namespace pipedem::search
