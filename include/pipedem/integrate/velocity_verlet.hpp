#pragma once
/// \file
/// \brief Velocity Verlet for translation and rotation of spheres.
#include "pipedem/dem/particle_set.hpp"

namespace pipedem::integrate {

/// \brief Kick-drift-kick (Swope et al. 1982): v += F/m dt/2, x += v dt, forces, v += F/m dt/2; the
/// same for the spin with torque / inertia. Forces therefore see the half-step velocity.
/// One particle per call: the soil runs the loop, fused with its own passes over the particles.
struct VelocityVerlet {
  /// Opening half of particle i: kick by the last forces, then drift to the next position.
  PIPEDEM_INLINE void first_half(dem::ParticleSet& p, Eigen::Index i, double dt) const {
    kick(p, i, 0.5 * dt);
    p.position_m.col(i) += dt * p.velocity_mps.col(i);
  }
  /// Closing half of particle i: kick by its new force and torque.
  PIPEDEM_INLINE void second_half(dem::ParticleSet& p, Eigen::Index i, double dt) const { kick(p, i, 0.5 * dt); }

 private:
  /// v += F/m h, w += T/I h for particle i.
  PIPEDEM_INLINE static void kick(dem::ParticleSet& p, Eigen::Index i, double h) {
    const Eigen::Array2d kick = h / Eigen::Array2d(p.mass_kg[i], p.inertia_kgm2[i]);  // one packed division
    p.velocity_mps.col(i) += kick[0] * p.force_n.col(i);
    p.spin_radps.col(i) += kick[1] * p.torque_nm.col(i);
  }
};

}  // namespace pipedem::integrate
