#pragma once
/// \file
/// \brief Velocity Verlet for translation and rotation of spheres.
#include <cstdint>

#include "pipedem/dem/particle_set.hpp"

namespace pipedem::integrate {

/// \brief Kick-drift-kick (Swope et al. 1982): v += F/m dt/2, x += v dt, forces, v += F/m dt/2; the
/// same for the spin with torque / inertia. Forces therefore see the half-step velocity.
struct VelocityVerlet {
  void first_half(dem::ParticleSet& p, double dt) const {
    const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) {
      kick(p, static_cast<Eigen::Index>(k), 0.5 * dt);
      p.position_m.col(static_cast<Eigen::Index>(k)) += dt * p.velocity_mps.col(static_cast<Eigen::Index>(k));
    }
  }
  void second_half(dem::ParticleSet& p, double dt) const {
    const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) kick(p, static_cast<Eigen::Index>(k), 0.5 * dt);
  }

 private:
  /// v += F/m h, w += T/I h for particle i.
  PIPEDEM_INLINE static void kick(dem::ParticleSet& p, Eigen::Index i, double h) {
    p.velocity_mps.col(i) += (h / p.mass_kg[i]) * p.force_n.col(i);
    p.spin_radps.col(i) += (h / p.inertia_kgm2[i]) * p.torque_nm.col(i);
  }
};

}  // namespace pipedem::integrate
