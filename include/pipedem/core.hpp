#pragma once
/// \file
/// \brief Module header: the core (types, errors, none, conventions, version).
#include "pipedem/core/conventions.hpp"
#include "pipedem/core/errors.hpp"
#include "pipedem/core/none.hpp"
#include "pipedem/core/types.hpp"
#include "pipedem/core/version.hpp"
