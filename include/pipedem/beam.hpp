#pragma once
/// \file
/// \brief Module header: the pipe as a 3D finite-element beam (linear elastic so far).
#include "pipedem/beam/central_difference.hpp"
#include "pipedem/beam/constrained_system.hpp"
#include "pipedem/beam/bilinear_steel.hpp"
#include "pipedem/beam/element_results.hpp"
#include "pipedem/beam/euler_bernoulli.hpp"
#include "pipedem/beam/fibre_element.hpp"
#include "pipedem/beam/fibre_section.hpp"
#include "pipedem/beam/nonlinear_static.hpp"
#include "pipedem/beam/linear_elastic.hpp"
#include "pipedem/beam/model.hpp"
#include "pipedem/beam/newmark.hpp"
#include "pipedem/beam/section.hpp"
