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
  // Set only by frictional_force<true> (an energy-tracking soil):
  Vec3 dashpot_n;      ///< the dashpot part of force_on_i_n: total minus the springs' kn delta n - kt s, or minus kn delta n and the slider's [N]
  Vec3 slider_n;       ///< sliding: the tangential force, which the slider carries; else 0 [N]
  double stored_j;     ///< energy in the normal and tangential springs after this evaluation [J]
  double released_j;   ///< the slider's share of the tangential spring's energy change since the last evaluation (slider_released_j) [J]
};

/// \brief What an energy-tracking contact keeps of its shear spring's last evaluation, so that the
/// slider's account closes where the contact changes between sticking and sliding, or ends. A
/// spring's work is summed per step, from one evaluation to the next: the opening half kick of the
/// first and the closing one of the second. Where both stick, the spring's energy change is that
/// work (up to the spring's integration error, second order); where either slides, the slider
/// takes what the spring's energy change and the forces' work leave over. So a change from sticking
/// to sliding (or the contact's end) books the sticking spring force's opening half kick too, and
/// a change from sliding to sticking the new spring force's closing one, each estimated as the force
/// times the contact's tangential velocity times dt / 2 (the power of a contact force on both bodies
/// is F . v_contact). Without these, each change left an error of that size, so that the balance
/// converged at the first order in dt (docs/dem.md, "Energy balance").
struct SliderMemory {
  bool sliding = false;         ///< the last evaluation slid (or the contact is new)
  double opening_work_j = 0.0;  ///< sticking: -k s . v dt / 2, its spring force's work in the opening half kick [J]
};

/// \brief The slider's share of a shear spring's evaluation (stiffness k, the elongation's squared
/// length `entry_sq` before it and the elongation `after` it, the increment's velocity v; `sliding`:
/// this evaluation slid): what `released_j` books. The memory is updated.
PIPEDEM_INLINE double slider_released_j(double k, double entry_sq, const Vec3& after, const Vec3& v, double dt_s, bool sliding,
                                        SliderMemory& memory) {
  double released = 0.0;
  if (sliding) {
    released = 0.5 * k * (entry_sq - after.squaredNorm());
    if (!memory.sliding) released -= memory.opening_work_j;  // the sticking force's opening half kick
  } else if (memory.sliding) {
    released = 0.5 * k * (entry_sq - after.squaredNorm()) + 0.5 * k * after.dot(v) * dt_s;  // and this force's closing one
  }
  memory.sliding = sliding;
  memory.opening_work_j = sliding ? 0.0 : -0.5 * k * after.dot(v) * dt_s;
  return released;
}

/// What a contact that ends gives up to the slider: its spring's energy and, if it stuck, the
/// work its force did in the opening half kick since (SliderMemory).
PIPEDEM_INLINE double released_at_end_j(double stored_j, const SliderMemory& memory) {
  return stored_j - (memory.sliding ? 0.0 : memory.opening_work_j);
}

/// \brief Energy in a normal spring F = kn delta whose tangent is kn_tangent: for a power law
/// F = K delta^p the integral is F delta / (p + 1), and p = kn_tangent / kn (1/2 kn delta^2 linear,
/// 2/5 kn delta^2 Hertz).
PIPEDEM_INLINE double normal_spring_energy_j(const Coefficients& k, double overlap_m) {
  return overlap_m > 0.0 ? k.kn * k.kn * overlap_m * overlap_m / (k.kn + k.kn_tangent) : 0.0;
}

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

namespace detail {
/// The body of both frictional_force overloads below (memory: null without TrackEnergy).
template <bool TrackEnergy>
PIPEDEM_INLINE ForceResult frictional_force(const Coefficients& k, double min_normal_n, const ContactPoint& c, Vec3& spring_m, double dt_s,
                                            BondLimits bond, [[maybe_unused]] SliderMemory* memory) {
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

  [[maybe_unused]] const double entry_sq = spring_m.squaredNorm();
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
    if constexpr (TrackEnergy) {
      // the slider carries the whole tangential force (the spring's and the tangential dashpot's
      // share together: taking the dashpot's -ct vt as a dashpot's would book a heavily damped
      // slide as negative friction and more than all of its loss as the dashpot's)
      r.slider_n = ft;
    }
  } else if constexpr (TrackEnergy) {
    r.slider_n.setZero();
  }
  if constexpr (TrackEnergy) {
    r.released_j = slider_released_j(k.kt, entry_sq, spring_m, vt, dt_s, r.sliding, *memory);
  }
  r.tangential_n = ft;
  r.force_on_i_n = fn * n + ft;
  if constexpr (TrackEnergy) {
    // total = springs + dashpots exactly, also at the no-tension limit (the dashpot part is then
    // -kn delta); while sliding the tangential force is the slider's (slider_n), and the dashpots'
    // part is the normal one alone
    r.dashpot_n = r.force_on_i_n - (k.kn * c.overlap_m) * n - (r.sliding ? ft : Vec3(-k.kt * spring_m));
    r.stored_j = normal_spring_energy_j(k, c.overlap_m) + 0.5 * k.kt * spring_m.squaredNorm();
  }
  return r;
}
}  // namespace detail

/// \brief Forces of one contact. `spring_m` is the tangential spring elongation (history),
/// updated in place. `min_normal_n` is 0 for "no tension" (the contact ends when the force
/// reaches zero) or -inf (ends at zero overlap; a tensile damping force is allowed).
/// With TrackEnergy the result also splits the force into springs, dashpots and (while sliding) the
/// slider, and reports the springs' energy (no cohesion: a bond's energy is not tracked), with
/// `memory` the contact's SliderMemory (updated; required: without it the account of a change
/// between sticking and sliding would be first order in dt, silently). While it
/// slides the slider dissipates the energy the spring gives up plus the work the force it carries
/// takes from the bodies, summed with the bodies' kick velocities (dem/energy_budget.hpp): the work
/// of the force as applied. Yade's (F_trial - F) . F / kt (Smilauer et al. 2015) takes the slip at
/// the half-step velocity instead: on a sphere sliding into rolling it leaves 2.1e-4 of the
/// energy unaccounted against 5.7e-5 this way (tests/dem/energy.cpp).
template <bool TrackEnergy>
  requires TrackEnergy
PIPEDEM_INLINE ForceResult frictional_force(const Coefficients& k, double min_normal_n, const ContactPoint& c, Vec3& spring_m, double dt_s,
                                            BondLimits bond, SliderMemory& memory) {
  return detail::frictional_force<true>(k, min_normal_n, c, spring_m, dt_s, bond, &memory);
}

/// The same without the energy account (an energy-tracking soil passes its SliderMemory).
template <bool TrackEnergy = false>
  requires(!TrackEnergy)
PIPEDEM_INLINE ForceResult frictional_force(const Coefficients& k, double min_normal_n, const ContactPoint& c, Vec3& spring_m, double dt_s,
                                            BondLimits bond) {
  return detail::frictional_force<false>(k, min_normal_n, c, spring_m, dt_s, bond, nullptr);
}

}  // namespace pipedem::contact
