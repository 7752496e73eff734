#pragma once
/// \file
/// \brief Module header: walls, boxes of moving parts, periodic axes.
#include "pipedem/walls/box.hpp"
#include "pipedem/walls/periodic.hpp"
#include "pipedem/walls/wall.hpp"
