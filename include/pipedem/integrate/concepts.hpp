#pragma once
/// \file
/// \brief The integrator slot: two half steps around the force evaluation.
#include <concepts>

#include "pipedem/dem/particle_set.hpp"

namespace pipedem::integrate {

/// \brief first_half(p, dt) advances to the positions of the next step (and the velocities the
/// forces will see); second_half(p, dt) completes the velocities from the new forces.
template <class I>
concept Integrator = requires(I& integ, dem::ParticleSet& p, double dt) {
  integ.first_half(p, dt);
  integ.second_half(p, dt);
};

template <class I>
constexpr bool check_integrator() {
  static_assert(requires(I& i, dem::ParticleSet& p, double dt) { i.first_half(p, dt); },
                "Integrator needs void first_half(ParticleSet&, dt_s): kick and drift to the next positions");
  static_assert(requires(I& i, dem::ParticleSet& p, double dt) { i.second_half(p, dt); },
                "Integrator needs void second_half(ParticleSet&, dt_s): the closing kick from the new forces");
  return true;
}

}  // namespace pipedem::integrate
