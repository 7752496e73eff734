#pragma once
/// \file
/// \brief The integrator slot: two half steps around the force evaluation.
#include <concepts>

#include "pipedem/dem/particle_set.hpp"

namespace pipedem::integrate {

/// \brief first_half(p, i, dt) advances particle i to its position of the next step (and the
/// velocity the forces will see); second_half(p, i, dt) completes its velocity from the new force.
/// One particle per call, const: the soil calls them concurrently for different particles, inside
/// its own passes (the opening half with the rebuild check, the closing half with the gather).
template <class I>
concept Integrator = requires(const I& integ, dem::ParticleSet& p, Eigen::Index i, double dt) {
  integ.first_half(p, i, dt);
  integ.second_half(p, i, dt);
};

template <class I>
constexpr bool check_integrator() {
  static_assert(requires(const I& i, dem::ParticleSet& p, Eigen::Index k, double dt) { i.first_half(p, k, dt); },
                "Integrator needs void first_half(ParticleSet&, Eigen::Index particle, double dt_s) const: kick and drift one particle to its next position");
  static_assert(requires(const I& i, dem::ParticleSet& p, Eigen::Index k, double dt) { i.second_half(p, k, dt); },
                "Integrator needs void second_half(ParticleSet&, Eigen::Index particle, double dt_s) const: the closing kick of one particle from its new force");
  return true;
}

}  // namespace pipedem::integrate
