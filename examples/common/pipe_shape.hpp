#pragma once
// The pipe's shape beside a packing: a bed brought to rest on a pipe bent that pipe (70 um at
// reverse_fault's default size); a run on that packing whose pipe started straight would push it
// back up into the bed and set the bed moving (docs/reverse_fault.md, "The start"). Written next to
// the packing as <packing stem>_pipe.txt, read back into PipeSetup::start_displacements:
//
//     pipedem-pipe-shape 1
//     nodes <n>
//     <ux> <uy> <uz> <rx> <ry> <rz>      (n lines: a pipe's displacements(), m and rad)
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <pipedem/pipedem.hpp>

namespace examples {

/// Where the shape of the pipe of the packing at `packing_path` is kept.
inline std::string pipe_shape_path(const std::string& packing_path) {
  std::filesystem::path p(packing_path);
  return (p.parent_path() / (p.stem().string() + "_pipe.txt")).string();
}

inline void save_pipe_shape(const std::string& path, const Eigen::VectorXd& u) {
  pipedem::io::AtomicFile f(path);
  auto& o = f.stream();
  o.precision(17);
  o << "pipedem-pipe-shape 1\nnodes " << u.size() / 6 << '\n';
  for (Eigen::Index k = 0; k + 5 < u.size(); k += 6)
    o << u[k] << ' ' << u[k + 1] << ' ' << u[k + 2] << ' ' << u[k + 3] << ' ' << u[k + 4] << ' ' << u[k + 5] << '\n';
  f.commit();
}

/// The shape kept at `path`, or none if there is no such file (a packing saved without it). Throws
/// input_error on a malformed file or one for another number of nodes.
inline std::optional<Eigen::VectorXd> load_pipe_shape(const std::string& path, pipedem::index_t nodes) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line, word;
  long long n = -1;
  if (!std::getline(in, line) || line.rfind("pipedem-pipe-shape 1", 0) != 0) throw pipedem::input_error(path + " line 1", line.substr(0, 40), "'pipedem-pipe-shape 1'");
  if (!std::getline(in, line) || !(std::istringstream(line) >> word >> n) || word != "nodes" || n != static_cast<long long>(nodes))
    throw pipedem::input_error(path + " line 2", line.substr(0, 40), "'nodes " + std::to_string(nodes) + "' (the pipe of this scene)");
  Eigen::VectorXd u(6 * nodes);
  for (Eigen::Index k = 0; k < u.size(); ++k)
    if (!(in >> u[k]) || !std::isfinite(u[k])) throw pipedem::input_error(path, "value " + std::to_string(k), "6 finite numbers per node");
  return u;
}

}  // namespace examples
