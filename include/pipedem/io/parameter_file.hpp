#pragma once
/// \file
/// \brief Scene parameters in a text file, one `name value` pair per line, so that a run's settings
/// can be kept beside its results and replayed. '#' starts a comment (at the start of a line or
/// after the value); blank lines are skipped. Names are lower-case words joined by '-' (the
/// examples' option names without the leading "--"); a name given twice is an error, so a file
/// never silently overrides itself. Values are single words; numbers are read by parse_number().
///
///     # paper 001 at the default scale
///     slip-m        0.1
///     pipe-modulus  1e7     # Pa, REFERENCES.md
#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

#include "pipedem/core/errors.hpp"

namespace pipedem::io {

struct Parameter {
  std::string name;
  std::string value;
  std::size_t line = 0;  ///< line number in the file, from 1
};

/// \brief A whole word read as a finite number. Throws input_error naming `field` otherwise
/// (trailing characters, an empty word, inf and nan are refused).
inline double parse_number(const std::string& field, const std::string& text) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(x)) throw input_error(field, text.substr(0, 80), "a finite number");
  return x;
}

inline bool valid_parameter_name(const std::string& s) {
  if (s.empty() || s.size() > 64 || s.front() == '-' || s.back() == '-') return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

/// \brief Read `name value` lines. Throws input_error naming the file and line on a malformed line
/// (the reader is fuzzed: tests/fuzz).
inline std::vector<Parameter> parse_parameters(std::istream& in, const std::string& file = "parameters") {
  std::vector<Parameter> out;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    std::istringstream s(hash == std::string::npos ? line : line.substr(0, hash));
    std::string name, value, extra;
    if (!(s >> name)) continue;
    const std::string where = file + " line " + std::to_string(number);
    if (!valid_parameter_name(name))
      throw input_error(where, name.substr(0, 80), "a name of lower-case letters, digits and inner '-' (at most 64)");
    if (!(s >> value)) throw input_error(where, name, "'name value'");
    if (s >> extra) throw input_error(where, extra.substr(0, 80), "one value after '" + name + "'");
    for (const auto& p : out)
      if (p.name == name) throw input_error(where, name, "each name once (first given on line " + std::to_string(p.line) + ")");
    out.push_back({name, value, number});
  }
  if (in.bad()) throw input_error(file, "unreadable", "a readable text file");
  return out;
}

inline std::vector<Parameter> load_parameters(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error("parameter file", path, "a readable file");
  return parse_parameters(in, path);
}

}  // namespace pipedem::io
