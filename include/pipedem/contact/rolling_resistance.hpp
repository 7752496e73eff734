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

}  // namespace pipedem::contact
