#pragma once
/// \file
/// \brief Module header: particle-pipe contacts and the load transfer to the pipe's nodes.
#include "pipedem/coupling/load_transfer.hpp"
#include "pipedem/coupling/pipe_contacts.hpp"
#include "pipedem/coupling/pipe_loads_csv.hpp"
#include "pipedem/coupling/pipe_spring.hpp"
#include "pipedem/coupling/pipe_start.hpp"
#include "pipedem/coupling/pipe_state.hpp"
