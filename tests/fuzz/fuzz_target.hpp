#pragma once
// The shared shape of the AFL++ harnesses (scripts/fuzz.sh builds them): hand each input to a
// reader, accept pipedem::input_error as the answer to bad input and abort on anything else, so
// that AFL++ records the input as a crash. One input from stdin per process (AFL++'s fork server;
// the classic instrumentation that works with Debian's g++ has no persistent mode), so a crash
// replays by hand with any compiler: `./fuzz_packing < input`.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>

#include <pipedem/core/errors.hpp>

template <class Reader>
void fuzz_one(Reader& reader, std::string bytes) {
  std::istringstream in(std::move(bytes));
  try {
    reader(in);
  } catch (const pipedem::input_error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an input_error: %s\n", e.what());
    std::abort();
  }
}

#define PIPEDEM_FUZZ_MAIN(reader)                                                                    \
  int main() {                                                                                       \
    fuzz_one(reader, std::string((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>())); \
    return 0;                                                                                        \
  }
