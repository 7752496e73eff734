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
      const auto i = static_cast<Eigen::Index>(k);
      p.velocity_mps.col(i) += (0.5 * dt / p.mass_kg[i]) * p.force_n.col(i);
      p.spin_radps.col(i) += (0.5 * dt / p.inertia_kgm2[i]) * p.torque_nm.col(i);
      p.position_m.col(i) += dt * p.velocity_mps.col(i);
    }
  }
  void second_half(dem::ParticleSet& p, double dt) const {
    const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      p.velocity_mps.col(i) += (0.5 * dt / p.mass_kg[i]) * p.force_n.col(i);
      p.spin_radps.col(i) += (0.5 * dt / p.inertia_kgm2[i]) * p.torque_nm.col(i);
    }
  }
};

}  // namespace pipedem::integrate
