// The parameter-file reader and the number parser every option goes through.
#include <doctest/doctest.h>

#include <sstream>
#include <string>

#include <pipedem/io/parameter_file.hpp>

using pipedem::input_error;
using pipedem::io::parse_number;
using pipedem::io::parse_parameters;

namespace {
std::string message_of(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)parse_parameters(in, "scene.txt");
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("parameter file: names, values, comments and line numbers as written") {
  std::istringstream in("# head\n\nslip-m 0.1\n  pipe-modulus\t1e7   # Pa\nout /tmp/a#b\n");
  const auto p = parse_parameters(in);
  REQUIRE(p.size() == 3);
  CHECK(p[0].name == "slip-m");
  CHECK(p[0].value == "0.1");
  CHECK(p[0].line == 3);
  CHECK(p[1].name == "pipe-modulus");
  CHECK(p[1].value == "1e7");
  CHECK(p[1].line == 4);
  CHECK(p[2].value == "/tmp/a");  // '#' starts a comment anywhere
  CHECK(parse_number("slip-m", p[0].value) == 0.1);
  CHECK(parse_number("pipe-modulus", p[1].value) == 1e7);
}

TEST_CASE("parameter file: each malformed line is refused naming the file, the line and the rule") {
  CHECK(message_of("slip-m\n").find("scene.txt line 1 = slip-m") != std::string::npos);
  CHECK(message_of("a 1\nslip-m 1 2\n").find("scene.txt line 2 = 2 is invalid; allowed: one value after 'slip-m'") != std::string::npos);
  CHECK(message_of("Slip 1\n").find("lower-case") != std::string::npos);
  CHECK(message_of("--slip 1\n").find("lower-case") != std::string::npos);
  CHECK(message_of("x 1\n\nx 2\n").find("line 3 = x is invalid; allowed: each name once (first given on line 1)") != std::string::npos);
  CHECK(message_of(std::string(65, 'a') + " 1\n").find("at most 64") != std::string::npos);
  CHECK(message_of("").empty());
}

TEST_CASE("numbers: whole word, finite, as std::strtod reads it") {
  CHECK(parse_number("f", "-2.5e-3") == -2.5e-3);
  CHECK(parse_number("f", "7") == 7.0);
  for (const char* bad : {"", "1x", "x1", "nan", "inf", "-inf", "1e999", "0x", " ", "1 2"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(parse_number("f", bad), input_error);
  }
  try {
    (void)parse_number("pipe-modulus", "1e7Pa");
    FAIL("accepted a number with a unit");
  } catch (const input_error& e) {
    CHECK(std::string(e.what()) == "pipe-modulus = 1e7Pa is invalid; allowed: a finite number");
  }
}
