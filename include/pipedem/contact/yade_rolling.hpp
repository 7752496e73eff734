#pragma once
/// \file
/// \brief Rolling resistance in the form Yade uses (Smilauer et al. 2010; paper 004, eqs. 8-11).
#include <algorithm>
#include <cmath>

#include "pipedem/contact/rolling_resistance.hpp"
#include "pipedem/core/errors.hpp"

namespace pipedem::contact {

/// \brief K_r = beta_r ((r_A + r_B)/2)^2 K_T, |M_r| <= eta_r |F_N| (r_A + r_B)/2; against a wall the
/// mean radius is the particle's radius (and against a pipe: coupling/pipe_contacts.hpp).
struct YadeRolling {
  double stiffness_coefficient = 0.0;  ///< beta_r [-]
  double moment_coefficient = 0.0;     ///< eta_r [-]

  using history_type = RollingHistory;

  void validate() const {
    check::non_negative("yade_rolling.stiffness_coefficient", stiffness_coefficient);
    check::non_negative("yade_rolling.moment_coefficient", moment_coefficient);
  }
  void prepare() { validate(); }

  double stiffness(const Coefficients& k, double ri, double rj) const {
    const double rm = std::isfinite(rj) ? 0.5 * (ri + rj) : ri;
    return stiffness_coefficient * rm * rm * k.kt;
  }
  double damping() const { return 0.0; }

  Vec3 moment(const ContactPoint& c, const Coefficients& k, double normal_n, history_type& h, double dt) const {
    const double rm = c.mean_radius_m();
    return rolling_moment(stiffness_coefficient * rm * rm * k.kt, 0.0,
                          moment_coefficient * std::max(normal_n, 0.0) * rm, c, h, dt);
  }
};

}  // namespace pipedem::contact
