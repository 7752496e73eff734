#pragma once
/// \file
/// \brief Writes a gnuplot script and runs it, if gnuplot is installed, to make a PNG.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "pipedem/io/atomic_file.hpp"

namespace pipedem::io {

/// \brief Writes `script` to `path` and runs gnuplot on it from the script's folder. Returns
/// false (and leaves the script for later use) if gnuplot is missing or fails.
inline bool run_gnuplot(const std::filesystem::path& path, const std::string& script) {
  {
    AtomicFile f(path);
    f.stream() << script;
    f.commit();
  }
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return false;
  const std::string dir = path.has_parent_path() ? path.parent_path().string() : std::string(".");
  const std::string cmd = "cd '" + dir + "' && gnuplot '" + path.filename().string() + "'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace pipedem::io
