#pragma once
/// \file
/// \brief Hertz-Mindlin (no-slip) with viscous damping from restitution.
#include <algorithm>
#include <cmath>

#include "pipedem/contact/contact_point.hpp"
#include "pipedem/core/errors.hpp"

namespace pipedem::contact {

/// \brief F_n = 4/3 E* sqrt(R*) delta^1.5 (Hertz 1882); tangential stiffness 8 G* sqrt(R* delta)
/// (Mindlin 1949); dashpots 2 sqrt(5/6) beta sqrt(S m*) with beta = ln e / sqrt(ln^2 e + pi^2)
/// (Tsuji et al. 1992; the form of Antypov and Elliott 2011).
///
/// Both bodies are of this material unless other_young_modulus_pa > 0 (a wall of another material).
struct HertzMindlin {
  double young_modulus_pa = 0.0;
  double poisson_ratio = 0.0;
  double restitution = 1.0;             ///< e in (0, 1]
  double friction_coefficient = 0.0;    ///< mu
  double other_young_modulus_pa = 0.0;  ///< 0: same as young_modulus_pa
  double other_poisson_ratio = -1.0;    ///< < 0: same as poisson_ratio

  void validate() const {
    check::positive("hertz_mindlin.young_modulus_pa", young_modulus_pa);
    check::in_range("hertz_mindlin.poisson_ratio", poisson_ratio, -0.999, 0.5, "(-1, 0.5]");
    check::in_range("hertz_mindlin.restitution", restitution, 1e-9, 1.0, "(0, 1]");
    check::non_negative("hertz_mindlin.friction_coefficient", friction_coefficient);
    check::non_negative("hertz_mindlin.other_young_modulus_pa", other_young_modulus_pa);
  }
  void prepare() {
    validate();
    const double e2 = other_young_modulus_pa > 0.0 ? other_young_modulus_pa : young_modulus_pa;
    const double n2 = other_poisson_ratio >= 0.0 ? other_poisson_ratio : poisson_ratio;
    const double n1 = poisson_ratio, e1 = young_modulus_pa;
    derived.e_star = 1.0 / ((1.0 - n1 * n1) / e1 + (1.0 - n2 * n2) / e2);
    derived.g_star = 1.0 / (2.0 * (2.0 - n1) * (1.0 + n1) / e1 + 2.0 * (2.0 - n2) * (1.0 + n2) / e2);
    const double l = std::log(restitution);
    derived.damping_factor = 2.0 * std::sqrt(5.0 / 6.0) * (-l) / std::sqrt(l * l + pi * pi);
  }
  double min_normal_force_n() const { return 0.0; }
  double effective_modulus_pa() const { return derived.e_star; }

  Coefficients coefficients(const ContactPoint& c) const {
    return at(c.effective_radius_m(), c.effective_mass_kg(), c.overlap_m);
  }

  /// A Hertz contact has no stiffness before it is loaded, so the set-up estimate uses the Rayleigh
  /// time (rayleigh_time_step_s, REFERENCES.md); during the run the actual overlaps are checked.
  Coefficients time_step_coefficients(double, double, double, double) const { return {}; }

  /// Rayleigh time T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766) for a sphere of radius r and
  /// mass m (Li et al. 2005; REFERENCES.md). Use a fraction 0.1-0.3 of it.
  double rayleigh_time_step_s(double r, double m) const {
    const double rho = m / (4.0 / 3.0 * pi * r * r * r);
    const double g = young_modulus_pa / (2.0 * (1.0 + poisson_ratio));
    return pi * r * std::sqrt(rho / g) / (0.1631 * poisson_ratio + 0.8766);
  }

  /// Set by prepare(): E*, G* and the damping factor 2 sqrt(5/6) (-beta).
  struct Derived {
    double e_star = 0.0, g_star = 0.0, damping_factor = 0.0;
  } derived{};

 private:
  Coefficients at(double r_eff, double m_eff, double overlap) const {
    const double root = std::sqrt(r_eff * std::max(overlap, 0.0));
    const double sn = 2.0 * derived.e_star * root;  // dF_n / d delta
    const double st = 8.0 * derived.g_star * root;
    Coefficients k;
    k.kn = 2.0 / 3.0 * sn;  // secant: F_n = kn delta
    k.kn_tangent = sn;
    k.kt = st;
    k.cn = derived.damping_factor * std::sqrt(sn * m_eff);
    k.ct = derived.damping_factor * std::sqrt(st * m_eff);
    k.mu = friction_coefficient;
    return k;
  }
};

}  // namespace pipedem::contact
