#pragma once
/// \file
/// \brief Local non-viscous damping (Cundall 1987), as Yade's NewtonIntegrator damping (paper 004: 0.2).
#include <cmath>

#include "pipedem/core/errors.hpp"
#include "pipedem/integrate/velocity_verlet.hpp"

namespace pipedem::integrate {

/// \brief Wraps an integrator: before the closing kick each force and torque component is scaled
/// by (1 - lambda sign(F_k v_k)), which removes a fraction lambda of the power it puts in.
/// The damped force stays in ParticleSet::force_n and is used by the next opening kick too.
template <class Inner = VelocityVerlet>
struct LocalDamping {
  double coefficient = 0.0;  ///< lambda in [0, 1)
  Inner inner{};

  void validate() const { check::in_range("local_damping.coefficient", coefficient, 0.0, 0.999999, "[0, 1)"); }

  PIPEDEM_INLINE void first_half(dem::ParticleSet& p, Eigen::Index i, double dt) const { inner.first_half(p, i, dt); }
  PIPEDEM_INLINE void second_half(dem::ParticleSet& p, Eigen::Index i, double dt) const {
    const double l = coefficient;
    for (int c = 0; c < 3; ++c) {
      // velocity here is the half-step one: the power F v of this step
      p.force_n(c, i) *= 1.0 - l * sign(p.force_n(c, i) * p.velocity_mps(c, i));
      p.torque_nm(c, i) *= 1.0 - l * sign(p.torque_nm(c, i) * p.spin_radps(c, i));
    }
    inner.second_half(p, i, dt);
  }

 private:
  static double sign(double x) { return static_cast<double>((x > 0.0) - (x < 0.0)); }
};

}  // namespace pipedem::integrate
