#pragma once
/// \file
/// \brief Module header: atomic output files, CSV tables, VTK series (and their .pvd lists), parameter files, the progress line, state archives and the checkpoint file around them.
#include "pipedem/io/atomic_file.hpp"
#include "pipedem/io/checkpoint_file.hpp"
#include "pipedem/io/csv.hpp"
#include "pipedem/io/gnuplot.hpp"
#include "pipedem/io/parameter_file.hpp"
#include "pipedem/io/pipe_vtk.hpp"
#include "pipedem/io/progress.hpp"
#include "pipedem/io/pvd.hpp"
#include "pipedem/io/state_archive.hpp"
#include "pipedem/io/stop_signal.hpp"
#include "pipedem/io/vtk.hpp"
