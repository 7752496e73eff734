#pragma once
/// \file
/// \brief Linear spring-dashpot with a Coulomb slider (Cundall and Strack 1979; the laws of
/// papers 000 and 001, their parameter tables).
#include <limits>

#include "pipedem/contact/contact_point.hpp"
#include "pipedem/core/errors.hpp"

namespace pipedem::contact {

/// \brief F_n = kn overlap - c_n v_n, F_t from an incremental spring kt and dashpot c_t, |F_t| <= mu F_n.
///
/// The normal dashpot is c_n = normal_damping_nspm + m* normal_damping_per_mass_ps (the second form
/// is LAMMPS's gran/hooke gamma_n); likewise for the tangential one.
struct LinearSpringDashpot {
  double normal_stiffness_npm = 0.0;              ///< kn [N/m]
  double tangential_stiffness_npm = 0.0;          ///< kt [N/m]
  double normal_damping_nspm = 0.0;               ///< cn [N s/m]
  double tangential_damping_nspm = 0.0;           ///< ct [N s/m]
  double normal_damping_per_mass_ps = 0.0;        ///< gamma_n [1/s], adds m* gamma_n to cn
  double tangential_damping_per_mass_ps = 0.0;    ///< gamma_t [1/s], adds m* gamma_t to ct
  double friction_coefficient = 0.0;              ///< mu [-]
  bool no_tension = true;  ///< true: the contact ends when the force reaches zero (papers 000, 001);
                           ///< false: it ends at zero overlap, a tensile damping force allowed

  void validate() const {
    check::positive("linear_spring_dashpot.normal_stiffness_npm", normal_stiffness_npm);
    check::non_negative("linear_spring_dashpot.tangential_stiffness_npm", tangential_stiffness_npm);
    check::non_negative("linear_spring_dashpot.normal_damping_nspm", normal_damping_nspm);
    check::non_negative("linear_spring_dashpot.tangential_damping_nspm", tangential_damping_nspm);
    check::non_negative("linear_spring_dashpot.normal_damping_per_mass_ps", normal_damping_per_mass_ps);
    check::non_negative("linear_spring_dashpot.tangential_damping_per_mass_ps", tangential_damping_per_mass_ps);
    check::non_negative("linear_spring_dashpot.friction_coefficient", friction_coefficient);
  }
  void prepare() { validate(); }

  double min_normal_force_n() const {
    return no_tension ? 0.0 : -std::numeric_limits<double>::infinity();
  }

  Coefficients coefficients(const ContactPoint& c) const { return at_mass(c.effective_mass_kg()); }

  /// Coefficients for the time-step estimate of a contact between radii ri, rj and masses (wall:
  /// rj = inf, inv_mj = 0).
  Coefficients time_step_coefficients(double, double, double inv_mi, double inv_mj) const {
    return at_mass(1.0 / (inv_mi + inv_mj));
  }

  /// \brief The normal dashpot that gives restitution e for effective mass m* (REFERENCES.md):
  /// c_n = 2 zeta sqrt(kn m*), zeta = -ln e / sqrt(pi^2 + ln^2 e).
  static double damping_for_restitution(double e, double kn_npm, double mass_eff_kg) {
    check::in_range("restitution", e, 1e-12, 1.0, "(0, 1]");
    return 2.0 * damping_ratio_from_restitution(e) * std::sqrt(kn_npm * mass_eff_kg);
  }

 private:
  Coefficients at_mass(double m_eff) const {
    Coefficients k;
    k.kn = k.kn_tangent = normal_stiffness_npm;
    k.kt = tangential_stiffness_npm;
    k.cn = normal_damping_nspm + m_eff * normal_damping_per_mass_ps;
    k.ct = tangential_damping_nspm + m_eff * tangential_damping_per_mass_ps;
    k.mu = friction_coefficient;
    return k;
  }
};

}  // namespace pipedem::contact
