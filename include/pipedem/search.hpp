#pragma once
/// \file
/// \brief Module header: the four contact searches behind one interface.
#include "pipedem/search/brute_force.hpp"
#include "pipedem/search/cell_grid.hpp"
#include "pipedem/search/concepts.hpp"
#include "pipedem/search/kd_tree.hpp"
#include "pipedem/search/search_domain.hpp"
#include "pipedem/search/verlet_cells.hpp"
