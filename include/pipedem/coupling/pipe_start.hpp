#pragma once
/// \file
/// \brief How a pipe starts when the bed that settled on it is handed on (saved with its packing and
/// read back, or passed in memory): its shape as the bed bent it, and the springs of its contacts
/// with the grains. A pipe started straight under a bed that bent it pushes back up into the bed; its
/// contacts started with no tangential force let the grains that friction held on it slip. Either sets
/// a bed at rest moving (docs/reverse_fault.md, "The start"). PipeSetup::start takes one.
///
/// Kept beside a packing file (dem/packing/packing_file.hpp), as <packing stem>_pipe.txt:
///
///     pipedem-pipe-shape 2
///     nodes <n>
///     <ux> <uy> <uz> <rx> <ry> <rz>                         (n lines: a pipe's displacements(), m and rad)
///     pipe_contacts <k>
///     <row> <element> <spring x y z> <rolling x y z>       (k lines: the particle's row in the packing)
///
/// Version 1 has no pipe_contacts section. A packing read back numbers its particles' ids by row, so
/// the springs' particle ids read back are rows, as the packing's own springs are.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"
#include "pipedem/coupling/pipe_spring.hpp"
#include "pipedem/dem/particle_set.hpp"
#include "pipedem/io/atomic_file.hpp"

namespace pipedem::coupling {

/// A pipe's start: its shape (6 per node, as a pipe's displacements(); empty: straight) and its
/// contacts' springs (PipeContacts::springs(); empty: every contact starts from zero).
struct PipeStart {
  Eigen::VectorXd displacements{};
  std::vector<PipeSpring> contact_springs{};
};

/// Where the pipe start of the packing at `packing_path` is kept: <stem>_pipe.txt beside it.
inline std::string pipe_start_path(const std::string& packing_path) {
  const std::filesystem::path p(packing_path);
  return (p.parent_path() / (p.stem().string() + "_pipe.txt")).string();
}

/// \brief Write `start` (under a temporary name, renamed when complete) with round-trip precision,
/// its springs' particles by their rows in `p` as save_packing writes them (those of particles not
/// in `p` are left out).
inline void save_pipe_start(const std::string& path, const PipeStart& start, const dem::ParticleSet& p) {
  io::AtomicFile f(path);
  auto& o = f.stream();
  o.precision(17);
  const Eigen::VectorXd& u = start.displacements;
  o << "pipedem-pipe-shape 2\nnodes " << u.size() / 6 << '\n';
  for (Eigen::Index k = 0; k + 5 < u.size(); k += 6)
    o << u[k] << ' ' << u[k + 1] << ' ' << u[k + 2] << ' ' << u[k + 3] << ' ' << u[k + 4] << ' ' << u[k + 5] << '\n';
  auto row_of = p.indices_by_id();
  std::vector<const PipeSpring*> kept;
  for (const PipeSpring& s : start.contact_springs)
    if (row_of.count(s.particle)) kept.push_back(&s);
  o << "pipe_contacts " << kept.size() << '\n';
  const auto put = [&](const Vec3& v) { o << ' ' << v.x() << ' ' << v.y() << ' ' << v.z(); };
  for (const PipeSpring* s : kept) {
    o << row_of[s->particle] << ' ' << s->element;
    put(s->spring_m);
    put(s->rolling_rad);
    o << '\n';
  }
  f.commit();
}

/// \brief A pipe start read from `in` (save_pipe_start's format; `path` names it in errors). Throws
/// input_error naming the source and line of a malformed one, one for a pipe of another number of
/// nodes than `nodes`, or a spring's particle row outside [0, `particles`).
inline PipeStart parse_pipe_start(std::istream& in, const std::string& path, index_t nodes, index_t particles) {
  std::string line;
  int line_no = 0;
  const auto next = [&] { return ++line_no, static_cast<bool>(std::getline(in, line)); };
  const auto fail = [&](const std::string& expected) {
    return input_error(path + " line " + std::to_string(line_no), line.substr(0, 60), expected);
  };
  if (!next()) throw fail("'pipedem-pipe-shape 1' or 'pipedem-pipe-shape 2'");
  const bool with_contacts = line.rfind("pipedem-pipe-shape 2", 0) == 0;
  if (!with_contacts && line.rfind("pipedem-pipe-shape 1", 0) != 0) throw fail("'pipedem-pipe-shape 1' or 'pipedem-pipe-shape 2'");
  std::string word;
  long long n = -1, k = -1;
  if (!next() || !(std::istringstream(line) >> word >> n) || word != "nodes" || n != static_cast<long long>(nodes))
    throw fail("'nodes " + std::to_string(nodes) + "' (the pipe of this scene)");
  PipeStart out;
  out.displacements.resize(6 * static_cast<Eigen::Index>(nodes));
  for (index_t j = 0; j < nodes; ++j) {
    if (!next()) throw fail(std::to_string(nodes) + " node lines, found " + std::to_string(j));
    std::istringstream s(line);
    for (int d = 0; d < 6; ++d) s >> out.displacements[6 * static_cast<Eigen::Index>(j) + d];
    if (!s || !out.displacements.segment<6>(6 * static_cast<Eigen::Index>(j)).allFinite()) throw fail("'ux uy uz rx ry rz', finite");
  }
  if (!with_contacts) return out;
  if (!next() || !(std::istringstream(line) >> word >> k) || word != "pipe_contacts" || k < 0 || k > 1'000'000'000)
    throw fail("'pipe_contacts k' with 0 <= k <= 1e9");
  out.contact_springs.reserve(static_cast<std::size_t>(std::min<long long>(k, 1 << 16)));  // the count is the file's word, not yet its lines
  for (long long c = 0; c < k; ++c) {
    if (!next()) throw fail(std::to_string(k) + " pipe contact lines, found " + std::to_string(c));
    std::istringstream s(line);
    long long row = -1, element = -1;
    PipeSpring p;
    s >> row >> element >> p.spring_m.x() >> p.spring_m.y() >> p.spring_m.z() >> p.rolling_rad.x() >> p.rolling_rad.y() >> p.rolling_rad.z();
    if (!s) throw fail("'row element spring_x spring_y spring_z rolling_x rolling_y rolling_z'");
    if (row < 0 || row >= static_cast<long long>(particles)) throw fail("a particle row in [0, " + std::to_string(particles) + ")");
    if (element < 0 || element >= static_cast<long long>(nodes)) throw fail("an element in [0, " + std::to_string(nodes) + ") (the scene checks its own count)");
    if (!p.spring_m.allFinite() || !p.rolling_rad.allFinite()) throw fail("finite springs");
    p.particle = static_cast<id_t>(row);
    p.element = static_cast<std::uint32_t>(element);
    out.contact_springs.push_back(p);
  }
  return out;
}

/// \brief The pipe start kept at `path`, or none if there is no such file (a packing saved without
/// one); parse_pipe_start's errors for a malformed one.
inline std::optional<PipeStart> load_pipe_start(const std::string& path, index_t nodes, index_t particles) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  return parse_pipe_start(in, path, nodes, particles);
}

}  // namespace pipedem::coupling
