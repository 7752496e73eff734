#pragma once
/// \file
/// \brief Iwashita-Oda rolling resistance: a rotational spring and slider (Iwashita and Oda 1998;
/// paper 001, eq. 2).
#include <algorithm>

#include "pipedem/contact/rolling_resistance.hpp"
#include "pipedem/core/errors.hpp"

namespace pipedem::contact {

/// \brief M_r = -k_r theta_r - c_r w_r, |M_r| <= alpha B F_n.
///
/// Paper 001 calls B a "contact area"; M_max = alpha B F_n needs a length, so B is the mean radius
/// (r_i + r_j)/2 (r_i against a wall) unless lever_arm_m > 0 fixes it (REFERENCES.md).
struct IwashitaOdaRolling {
  double rolling_stiffness_nm_per_rad = 0.0;   ///< k_r [N m / rad] (paper 001: 30)
  double rolling_damping_nms_per_rad = 0.0;    ///< c_r [N m s / rad]
  double coefficient = 0.0;                    ///< alpha [-]
  double lever_arm_m = 0.0;                    ///< B [m]; 0 = mean radius

  using history_type = RollingHistory;

  void validate() const {
    check::non_negative("iwashita_oda.rolling_stiffness_nm_per_rad", rolling_stiffness_nm_per_rad);
    check::non_negative("iwashita_oda.rolling_damping_nms_per_rad", rolling_damping_nms_per_rad);
    check::non_negative("iwashita_oda.coefficient", coefficient);
    check::non_negative("iwashita_oda.lever_arm_m", lever_arm_m);
  }
  void prepare() { validate(); }

  double stiffness(const Coefficients&, double, double) const { return rolling_stiffness_nm_per_rad; }
  double damping() const { return rolling_damping_nms_per_rad; }

  Vec3 moment(const ContactPoint& c, const Coefficients&, double normal_n, history_type& h, double dt) const {
    const double b = lever_arm_m > 0.0 ? lever_arm_m : c.mean_radius_m();
    return rolling_moment(rolling_stiffness_nm_per_rad, rolling_damping_nms_per_rad,
                          coefficient * b * std::max(normal_n, 0.0), c, h, dt);
  }
};

}  // namespace pipedem::contact
