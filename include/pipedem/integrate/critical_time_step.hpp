#pragma once
/// \file
/// \brief The stable explicit step of a particle from the contacts it has (or is assumed to have).
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace pipedem::integrate {

/// \brief One contact of a particle as the time-step estimate sees it. The other body's inverse
/// mass, inverse inertia and radius are 0, 0 and (any) for a wall.
struct ContactModes {
  double kn = 0, cn = 0;  ///< normal tangent stiffness [N/m] and dashpot [N s/m]
  double kt = 0, ct = 0;  ///< tangential [N/m], [N s/m]
  double kr = 0, cr = 0;  ///< rolling [N m/rad], [N m s/rad]
  double inv_mass_other = 0, inv_inertia_other = 0, radius_other = 0;
};

/// Limits of one particle, per mode [s].
struct ModeLimits {
  double normal_s = std::numeric_limits<double>::infinity();
  double tangential_s = std::numeric_limits<double>::infinity();
  double rolling_s = std::numeric_limits<double>::infinity();
  double min() const { return std::min({normal_s, tangential_s, rolling_s}); }
};

/// \brief Stability limit of velocity Verlet for a mode of stiffness k and dashpot c on the
/// compliance (inverse mass) `a`: omega^2 = k a, 2 zeta omega = c a, and with the dashpot taken at
/// the half-step velocity dt_max = (2/omega)(sqrt(1 + zeta^2) - zeta) (REFERENCES.md).
inline double damped_limit(double k_times_a, double c_times_a) {
  if (k_times_a <= 0.0) return std::numeric_limits<double>::infinity();
  const double omega = std::sqrt(k_times_a);
  const double zeta = c_times_a / (2.0 * omega);
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

/// \brief The limit of a particle (mass m, inertia I, radius r) with the given contacts.
///
/// Each mode's largest frequency is bounded by a Gershgorin sum over the contacts: a contact of
/// stiffness k between compliances a_i and a_j adds k (a_i + sqrt(a_i a_j)). This is exact for one
/// contact with a wall (a_j = 0: omega^2 = k/m) and for a pair (equal masses: omega^2 = 2k/m = k/m*),
/// and for n equal contacts of equal particles gives sqrt(2) sqrt(m / sum k), paper 004 eq. 12.
/// The tangential mode moves the contact point through translation and rotation: a = 1/m + r^2/I
/// (3.5/m for a solid sphere). The rolling mode moves the spin: a = 1/I.
inline ModeLimits particle_limits(double m, double inertia, double r, std::span<const ContactModes> contacts) {
  const double an = 1.0 / m, at = 1.0 / m + r * r / inertia, ar = 1.0 / inertia;
  double kn = 0, cn = 0, kt = 0, ct = 0, kr = 0, cr = 0;
  for (const auto& c : contacts) {
    const double wn = an + std::sqrt(an * c.inv_mass_other);
    const double at_other = c.inv_mass_other + c.radius_other * c.radius_other * c.inv_inertia_other;
    const double wt = at + std::sqrt(at * at_other);
    const double wr = ar + std::sqrt(ar * c.inv_inertia_other);
    kn += c.kn * wn;
    cn += c.cn * wn;
    kt += c.kt * wt;
    ct += c.ct * wt;
    kr += c.kr * wr;
    cr += c.cr * wr;
  }
  return {damped_limit(kn, cn), damped_limit(kt, ct), damped_limit(kr, cr)};
}

}  // namespace pipedem::integrate
