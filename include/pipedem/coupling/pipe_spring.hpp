#pragma once
/// \file
/// \brief One particle-pipe contact's springs apart from any contact type: what a pipe's start
/// (pipe_start.hpp) keeps of a bed's pipe contacts, as dem/contact_springs.hpp keeps its grains'.
#include <cstdint>

#include "pipedem/core/types.hpp"

namespace pipedem::coupling {

/// The particle's id, the element it touches, the tangential spring's elongation of the particle
/// against the pipe [m] and the rolling spring's angle [rad] (zero without a rolling model).
struct PipeSpring {
  id_t particle = 0;
  std::uint32_t element = 0;
  Vec3 spring_m = Vec3::Zero(), rolling_rad = Vec3::Zero();
};

}  // namespace pipedem::coupling
