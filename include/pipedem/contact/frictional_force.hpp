#pragma once
/// \file
/// \brief The shared force kernel: normal spring-dashpot, incremental tangential spring with a
/// Coulomb slider, optional cohesive bond. Every law supplies only its coefficients.
#include <algorithm>
#include <cmath>

#include "pipedem/contact/contact_point.hpp"

namespace pipedem::contact {

/// Limits that a cohesive bond adds to a contact; zero when there is no bond.
struct BondLimits {
  double tension_n = 0.0;  ///< largest tensile normal force the bond carries [N]
  double shear_n = 0.0;    ///< shear strength added to the Coulomb limit [N]
};

/// Result of the kernel for one contact.
struct ForceResult {
  Vec3 force_on_i_n;   ///< total contact force on body i [N]
  Vec3 tangential_n;   ///< its tangential part [N]
  double normal_n;     ///< signed normal force (positive pushes apart) [N]
  bool bond_broken;    ///< the bond failed in this evaluation
  bool sliding;        ///< the Coulomb slider is active
};

/// \brief Rotate a history vector onto the plane normal to n (the contact plane turns with the
/// bodies). The normal part is removed; the length is restored (Luding 2008) when the plane turned
/// by more than about 1 mrad since the last step, where the projection alone would shorten it by
/// more than 1e-6 relative. Below that the projection is the rotation to within that accuracy, and
/// the contact needs no square root and no division.
PIPEDEM_INLINE void rotate_onto_plane(Vec3& h, const Vec3& n) {
  const double along = h.dot(n);
  const double before_sq = h.squaredNorm();
  h -= along * n;
  if (along * along > 1e-6 * before_sq) {
    const double after_sq = before_sq - along * along;
    if (after_sq > 0.0) h *= std::sqrt(before_sq / after_sq);
  }
}

/// \brief Forces of one contact. `spring_m` is the tangential spring elongation (history),
/// updated in place. `min_normal_n` is 0 for "no tension" (the contact ends when the force
/// reaches zero) or -inf (ends at zero overlap; a tensile damping force is allowed).
PIPEDEM_INLINE ForceResult frictional_force(const Coefficients& k, double min_normal_n, const ContactPoint& c,
                                    Vec3& spring_m, double dt_s, BondLimits bond) {
  ForceResult r;
  const Vec3& n = c.normal;
  const double vn = c.velocity_mps.dot(n);
  const Vec3 vt = c.velocity_mps - vn * n;
  double fn = k.kn * c.overlap_m - k.cn * vn;
  r.bond_broken = false;
  if (bond.tension_n > 0.0 && fn < -bond.tension_n) {
    r.bond_broken = true;
    bond = BondLimits{};
  }
  fn = std::max(fn, std::min(min_normal_n, -bond.tension_n));
  r.normal_n = fn;

  rotate_onto_plane(spring_m, n);
  spring_m += vt * dt_s;
  Vec3 ft = -k.kt * spring_m - k.ct * vt;
  double cap = k.mu * std::max(fn, 0.0) + bond.shear_n;
  const double ft_sq = ft.squaredNorm();
  r.sliding = false;
  if (ft_sq > cap * cap) {
    if (bond.shear_n > 0.0) {
      r.bond_broken = true;
      cap = k.mu * std::max(fn, 0.0);
    }
    r.sliding = true;
    ft *= cap / std::sqrt(ft_sq);
    // The spring keeps the elastic part of the limited force (Cundall and Strack 1979).
    spring_m = k.kt > 0.0 ? Vec3(-(ft + k.ct * vt) / k.kt) : Vec3::Zero();
  }
  r.tangential_n = ft;
  r.force_on_i_n = fn * n + ft;
  return r;
}

}  // namespace pipedem::contact
