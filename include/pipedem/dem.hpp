#pragma once
/// \file
/// \brief Module header: particles and the composed DEM soil, its checkpoints.
#include "pipedem/dem/packing.hpp"
#include "pipedem/dem/particle_set.hpp"
#include "pipedem/dem/soil.hpp"
#include "pipedem/dem/soil_checkpoint.hpp"
