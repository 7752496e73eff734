// AFL++ harness for the parameter-file reader (pipedem/io/parameter_file.hpp) and the number parser
// every option goes through.
#include <pipedem/io/parameter_file.hpp>

#include "fuzz_target.hpp"

namespace {
auto reader = [](std::istream& in) {
  for (const auto& p : pipedem::io::parse_parameters(in)) {
    try {
      (void)pipedem::io::parse_number(p.name, p.value);
    } catch (const pipedem::input_error&) {
    }
  }
};
}

PIPEDEM_FUZZ_MAIN(reader)
