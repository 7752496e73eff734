#pragma once
/// \file
/// \brief Module header: integrators, local damping, the critical time step.
#include "pipedem/integrate/concepts.hpp"
#include "pipedem/integrate/critical_time_step.hpp"
#include "pipedem/integrate/local_damping.hpp"
#include "pipedem/integrate/velocity_verlet.hpp"
