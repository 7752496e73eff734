#pragma once
/// \file
/// \brief What a contact law sees of one contact, and the coefficients it answers with.
#include <cmath>
#include <limits>

#include "pipedem/core/types.hpp"

namespace pipedem::contact {

/// \brief Geometry and relative motion of one contact between body i and body j.
///
/// For a wall, body j has radius +inf and inverse mass and inertia 0.
struct ContactPoint {
  Vec3 normal;           ///< unit normal from j to i
  double overlap_m;      ///< r_i + r_j - distance; > 0 in contact
  Vec3 velocity_mps;     ///< velocity of i relative to j at the contact point
  Vec3 spin_radps;       ///< spin of i minus spin of j
  double radius_i_m;
  double radius_j_m;     ///< +inf for a wall
  double inv_mass_i_pkg;
  double inv_mass_j_pkg; ///< 0 for a wall

  double effective_mass_kg() const { return 1.0 / (inv_mass_i_pkg + inv_mass_j_pkg); }
  /// R* = r_i r_j / (r_i + r_j), which is r_i for a wall.
  double effective_radius_m() const { return 1.0 / (1.0 / radius_i_m + 1.0 / radius_j_m); }
  /// (r_i + r_j) / 2, or r_i for a wall: the lever of the rolling laws.
  double mean_radius_m() const {
    return std::isfinite(radius_j_m) ? 0.5 * (radius_i_m + radius_j_m) : radius_i_m;
  }
};

/// \brief A law's answer for one contact: F_n = kn * overlap - cn * v_n (before the tension limit),
/// tangential spring kt and dashpot ct, Coulomb coefficient mu. kn_tangent is d F_n / d overlap
/// (equal to kn for a linear law), used by the time-step estimate.
struct Coefficients {
  double kn = 0, kn_tangent = 0, cn = 0, kt = 0, ct = 0, mu = 0;
};

/// Damping ratio from restitution for a linear spring-dashpot: zeta = -ln e / sqrt(pi^2 + ln^2 e)
/// (e.g. Schwager and Poeschel 2007; REFERENCES.md).
inline double damping_ratio_from_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(pi * pi + l * l);
}

}  // namespace pipedem::contact
