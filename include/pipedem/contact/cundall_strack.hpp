#pragma once
/// \file
/// \brief Cundall-Strack law with stiffness from modulus and radius, as Yade's FrictPhys (paper 004).
#include <cmath>

#include "pipedem/contact/contact_point.hpp"
#include "pipedem/core/errors.hpp"

namespace pipedem::contact {

/// \brief K_N = 2E_A r_A 2E_B r_B / (2E_A r_A + 2E_B r_B), K_T = alpha K_N, |F_T| <= |F_N| tan(phi)
/// (paper 004, eqs. 2-7). No viscous damping and no tension: energy leaves through local damping.
///
/// Against a wall the second body has r_B = inf and K_N tends to 2 E_A r_A.
struct CundallStrack {
  double young_modulus_pa = 0.0;       ///< E of the grains [Pa]
  double stiffness_ratio = 0.0;        ///< alpha = K_T / K_N [-]
  double friction_angle_deg = 0.0;     ///< phi_micro [deg]

  void validate() const {
    check::positive("cundall_strack.young_modulus_pa", young_modulus_pa);
    check::non_negative("cundall_strack.stiffness_ratio", stiffness_ratio);
    check::in_range("cundall_strack.friction_angle_deg", friction_angle_deg, 0.0, 89.999, "[0, 90) deg");
  }
  void prepare() {
    validate();
    derived.tan_phi = std::tan(friction_angle_deg * pi / 180.0);
  }
  double min_normal_force_n() const { return 0.0; }

  Coefficients coefficients(const ContactPoint& c) const { return at(c.radius_i_m, c.radius_j_m); }
  Coefficients time_step_coefficients(double ri, double rj, double, double) const { return at(ri, rj); }

  /// Set by prepare().
  struct Derived {
    double tan_phi = 0.0;
  } derived{};

 private:
  Coefficients at(double ri, double rj) const {
    const double a = 2.0 * young_modulus_pa * ri;
    // 2E r_j over 2E r_i + 2E r_j, written to stay finite as r_j -> inf (a wall).
    const double kn = std::isfinite(rj) ? a * (2.0 * young_modulus_pa * rj) / (a + 2.0 * young_modulus_pa * rj) : a;
    Coefficients k;
    k.kn = k.kn_tangent = kn;
    k.kt = stiffness_ratio * kn;
    k.mu = derived.tan_phi;
    return k;
  }
};

}  // namespace pipedem::contact
