#pragma once
/// \file
/// \brief The shared rolling kernel: an elastic-plastic rotational spring on the relative rolling
/// angle, with an optional dashpot, capped at a moment proportional to the normal force.
#include <cmath>

#include "pipedem/contact/contact_point.hpp"
#include "pipedem/contact/frictional_force.hpp"

namespace pipedem::contact {

/// Rolling history: the accumulated relative rolling angle vector in the contact plane [rad].
struct RollingHistory {
  Vec3 angle_rad = Vec3::Zero();
};

/// \brief Moment on body i (body j receives the opposite). The rolling angle accumulates the
/// tangential part of the relative spin (Smilauer et al. 2010, paper 004 eq. 8); M = -kr theta - cr w_r,
/// |M| <= cap; at the cap the spring keeps the elastic part, as the tangential slider does.
PIPEDEM_INLINE Vec3 rolling_moment(double kr, double cr, double cap_nm, const ContactPoint& c, RollingHistory& h,
                           double dt_s) {
  const Vec3& n = c.normal;
  const Vec3 w = c.spin_radps - c.spin_radps.dot(n) * n;
  rotate_onto_plane(h.angle_rad, n);
  h.angle_rad += w * dt_s;
  Vec3 m = -kr * h.angle_rad - cr * w;
  const double m_sq = m.squaredNorm();
  if (m_sq > cap_nm * cap_nm) {
    m *= cap_nm / std::sqrt(m_sq);
    h.angle_rad = kr > 0.0 ? Vec3(-(m + cr * w) / kr) : Vec3::Zero();
  }
  return m;
}

/// \brief A rolling moment split for an energy account: the moment on body i, its dashpot part,
/// the slider's part (while the cap holds it: the whole moment, as for the tangential slider),
/// the spring's energy after the evaluation and what it gave up while sliding.
struct RollingParts {
  Vec3 moment_nm, dashpot_nm, slider_nm;
  double stored_j, released_j;
};

/// \brief `rolling.moment(...)` with its parts (an energy-tracking soil, and the pipe contacts of
/// one). The rolling history must keep the spring's angle (angle_rad). `memory`: the contact's
/// rolling SliderMemory (frictional_force.hpp: the rolling slider's account across a change between
/// sticking and sliding; the moment's power is M . w for the relative rolling spin w).
template <class Rolling, class History>
PIPEDEM_INLINE RollingParts rolling_parts(const Rolling& rolling, const ContactPoint& c, const Coefficients& k, double normal_n,
                                          History& h, double dt_s, SliderMemory& memory) {
  static_assert(requires { h.angle_rad; }, "an energy account needs a rolling history with the spring's angle_rad");
  // the trial angle, as the rolling kernel forms it: the slider acted if the spring ended elsewhere
  const Vec3 w = c.spin_radps - c.spin_radps.dot(c.normal) * c.normal;
  const double entry_sq = h.angle_rad.squaredNorm();
  Vec3 trial = h.angle_rad;
  rotate_onto_plane(trial, c.normal);
  trial += w * dt_s;
  RollingParts out;
  out.moment_nm = rolling.moment(c, k, normal_n, h, dt_s);
  const double kr = rolling.stiffness(k, c.radius_i_m, c.radius_j_m);
  out.stored_j = 0.5 * kr * h.angle_rad.squaredNorm();
  const bool slid = (h.angle_rad - trial).squaredNorm() > 1e-24 * trial.squaredNorm();
  // at the cap the slider carries the whole moment, as the tangential slider its force
  out.slider_nm = slid ? out.moment_nm : Vec3::Zero();
  out.dashpot_nm = slid ? Vec3::Zero() : Vec3(out.moment_nm + kr * h.angle_rad);
  out.released_j = slider_released_j(kr, entry_sq, h.angle_rad, w, dt_s, slid, memory);
  return out;
}

}  // namespace pipedem::contact
