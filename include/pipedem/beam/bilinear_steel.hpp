#pragma once
/// \file
/// \brief Bilinear elasto-plastic steel for fibres: modulus E to yield, E_t after, separate tension
/// and compression yield stresses, linear kinematic hardening, integrated by a return map
/// (Simo and Hughes 1998, ch. 1; paper 000 table 2: 2.0e11 Pa, 1.4e9 Pa, +-2.41e8 Pa).
#include <cmath>

#include "pipedem/core/errors.hpp"

namespace pipedem::beam {

/// \brief The elastic range is [yield_compression_pa, yield_tension_pa] shifted by the back stress;
/// hardening H = E E_t / (E - E_t) moves it (kinematic), so unloading always follows E.
struct BilinearSteel {
  double young_modulus_pa = 2.0e11;
  double tangent_modulus_pa = 1.4e9;       ///< E_t after yield, in [0, E)
  double yield_tension_pa = 2.41e8;        ///< > 0
  double yield_compression_pa = -2.41e8;   ///< < 0
  double density_kgm3 = 7850.0;            ///< not in paper 000: a common steel value

  /// History of one fibre.
  struct State {
    double plastic_strain = 0.0;
    double back_stress_pa = 0.0;
    double equivalent_plastic_strain = 0.0;  ///< accumulated |d eps_p|
  };
  struct Response {
    double stress_pa;
    double tangent_pa;
  };

  void validate() const {
    check::positive("bilinear_steel.young_modulus_pa", young_modulus_pa);
    if (!(tangent_modulus_pa >= 0.0 && tangent_modulus_pa < young_modulus_pa))
      throw input_error("bilinear_steel.tangent_modulus_pa", tangent_modulus_pa, "[0, young_modulus_pa)");
    check::positive("bilinear_steel.yield_tension_pa", yield_tension_pa);
    if (!(yield_compression_pa < 0.0 && std::isfinite(yield_compression_pa)))
      throw input_error("bilinear_steel.yield_compression_pa", yield_compression_pa, "< 0 (compression is negative)");
    check::positive("bilinear_steel.density_kgm3", density_kgm3);
  }
  double hardening_pa() const { return young_modulus_pa * tangent_modulus_pa / (young_modulus_pa - tangent_modulus_pa); }

  /// \brief Stress at total strain `strain` from the committed history `s`; `s` is updated (the
  /// caller keeps the committed copy until the step converges).
  Response respond(double strain, State& s) const {
    const double e = young_modulus_pa, h = hardening_pa();
    const double trial = e * (strain - s.plastic_strain);
    const double relative = trial - s.back_stress_pa;
    double excess = 0.0;
    if (relative > yield_tension_pa) excess = relative - yield_tension_pa;
    else if (relative < yield_compression_pa) excess = relative - yield_compression_pa;
    if (excess == 0.0) return {trial, e};
    const double dgamma = excess / (e + h);
    s.plastic_strain += dgamma;
    s.back_stress_pa += h * dgamma;
    s.equivalent_plastic_strain += std::abs(dgamma);
    return {trial - e * dgamma, tangent_modulus_pa};
  }
};

}  // namespace pipedem::beam
