// AFL++ harness for the packing-file reader (pipedem/dem/packing/packing_file.hpp).
#include <pipedem/dem/packing/packing_file.hpp>

#include "fuzz_target.hpp"

namespace {
auto reader = [](std::istream& in) { (void)pipedem::dem::parse_packing(in); };
}

PIPEDEM_FUZZ_MAIN(reader)
