// AFL++ harness for the pipe-start reader (pipedem/coupling/pipe_start.hpp), for a pipe of 3 nodes
// in a packing of 10 particles.
#include <pipedem/coupling/pipe_start.hpp>

#include "fuzz_target.hpp"

namespace {
auto reader = [](std::istream& in) { (void)pipedem::coupling::parse_pipe_start(in, "fuzz input", 3, 10); };
}

PIPEDEM_FUZZ_MAIN(reader)
