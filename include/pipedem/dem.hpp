#pragma once
/// \file
/// \brief Module header: particles and the composed DEM soil.
#include "pipedem/dem/packing.hpp"
#include "pipedem/dem/particle_set.hpp"
#include "pipedem/dem/soil.hpp"
