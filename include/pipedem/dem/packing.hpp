#pragma once
/// \file
/// \brief Module header: building packings (size distributions, random clouds, deposition, radius
/// expansion), measuring them, and saving and loading them.
#include "pipedem/dem/packing/deposition.hpp"
#include "pipedem/dem/packing/packing_file.hpp"
#include "pipedem/dem/packing/packing_measures.hpp"
#include "pipedem/dem/packing/random_cloud.hpp"
#include "pipedem/dem/packing/size_distribution.hpp"
