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
/// (3.5/m for a solid sphere). The rolling mode moves the spin: a = 1/I. Contacts are added one
/// at a time, so a caller needs no list of them.
class ModeSums {
 public:
  ModeSums(double m, double inertia, double r) : an_(1.0 / m), at_(1.0 / m + r * r / inertia), ar_(1.0 / inertia) {}
  void add(const ContactModes& c) {
    const double wn = an_ + std::sqrt(an_ * c.inv_mass_other);
    const double at_other = c.inv_mass_other + c.radius_other * c.radius_other * c.inv_inertia_other;
    const double wt = at_ + std::sqrt(at_ * at_other);
    const double wr = ar_ + std::sqrt(ar_ * c.inv_inertia_other);
    kn_ += c.kn * wn;
    cn_ += c.cn * wn;
    kt_ += c.kt * wt;
    ct_ += c.ct * wt;
    kr_ += c.kr * wr;
    cr_ += c.cr * wr;
  }
  ModeLimits limits() const { return {damped_limit(kn_, cn_), damped_limit(kt_, ct_), damped_limit(kr_, cr_)}; }

 private:
  double an_, at_, ar_;
  double kn_ = 0, cn_ = 0, kt_ = 0, ct_ = 0, kr_ = 0, cr_ = 0;
};

/// particle_limits over a list of contacts.
inline ModeLimits particle_limits(double m, double inertia, double r, std::span<const ContactModes> contacts) {
  ModeSums s(m, inertia, r);
  for (const auto& c : contacts) s.add(c);
  return s.limits();
}

}  // namespace pipedem::integrate
