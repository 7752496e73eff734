#pragma once
/// \file
/// \brief Packings saved to and loaded from a text file, so that a scene's packing is built once and
/// reused. Format (one record per line, SI units, '#' starts a comment line):
///
///     pipedem-packing 1
///     box <lo_x> <lo_y> <lo_z> <hi_x> <hi_y> <hi_z>
///     count <n>
///     <x> <y> <z> <radius> <mass> <material>      (n lines)
#include <cmath>
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <vector>
#include <sstream>
#include <string>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"
#include "pipedem/dem/particle_set.hpp"
#include "pipedem/io/atomic_file.hpp"

namespace pipedem::dem {

/// A packing: spheres at rest and the box they were packed in.
struct Packing {
  ParticleSet particles;
  Vec3 lo_m = Vec3::Zero(), hi_m = Vec3::Zero();
};

/// \brief Write the particles' positions, radii, masses and materials with round-trip precision
/// (under a temporary name, renamed when complete).
inline void save_packing(const std::string& path, const ParticleSet& p, const Vec3& lo_m, const Vec3& hi_m) {
  io::AtomicFile f(path);
  auto& o = f.stream();
  o.precision(17);
  o << "pipedem-packing 1\nbox " << lo_m.x() << ' ' << lo_m.y() << ' ' << lo_m.z() << ' ' << hi_m.x() << ' ' << hi_m.y() << ' '
    << hi_m.z() << "\ncount " << p.size() << '\n';
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    o << p.position_m(0, k) << ' ' << p.position_m(1, k) << ' ' << p.position_m(2, k) << ' ' << p.radius_m[k] << ' '
      << p.mass_kg[k] << ' ' << p.material[i] << '\n';
  }
  f.commit();
}

/// \brief Read a packing written by save_packing(). Throws input_error naming the file, the line
/// and what was expected on a malformed file (the reader is fuzzed: tests/fuzz).
inline Packing parse_packing(std::istream& in, const std::string& name = "packing") {
  std::string line;
  std::size_t number = 0;
  auto fail = [&](const std::string& what) -> input_error {
    return input_error(name + " line " + std::to_string(number), line.substr(0, 80), what);
  };
  auto next = [&]() -> bool {
    while (std::getline(in, line)) {
      ++number;
      if (!line.empty() && line[0] != '#') return true;
    }
    return false;
  };
  if (!next() || line.rfind("pipedem-packing 1", 0) != 0) throw fail("'pipedem-packing 1'");
  Packing out;
  std::string word;
  if (!next()) throw fail("'box lo_x lo_y lo_z hi_x hi_y hi_z'");
  {
    std::istringstream s(line);
    s >> word;
    for (int k = 0; k < 3; ++k) s >> out.lo_m[k];
    for (int k = 0; k < 3; ++k) s >> out.hi_m[k];
    if (!s || word != "box") throw fail("'box lo_x lo_y lo_z hi_x hi_y hi_z'");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(out.lo_m[k]) || !std::isfinite(out.hi_m[k]) || !(out.hi_m[k] > out.lo_m[k])) throw fail("a finite box with hi > lo");
  }
  long long n = -1;
  if (!next()) throw fail("'count n'");
  {
    std::istringstream s(line);
    s >> word >> n;
    if (!s || word != "count" || n < 0 || n > 100'000'000) throw fail("'count n' with 0 <= n <= 1e8");
  }
  std::vector<Vec3> x;
  std::vector<double> r, m;
  std::vector<std::uint16_t> mat;
  x.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 20)));
  for (long long i = 0; i < n; ++i) {
    if (!next()) throw fail(std::to_string(n) + " particle lines, found " + std::to_string(i));
    std::istringstream s(line);
    Vec3 p;
    double radius = 0, mass = 0;
    long material = -1;
    s >> p.x() >> p.y() >> p.z() >> radius >> mass >> material;
    if (!s) throw fail("'x y z radius mass material'");
    if (!p.allFinite()) throw fail("a finite position");
    if (!(radius > 0.0) || !std::isfinite(radius)) throw fail("radius finite and > 0");
    if (!(mass > 0.0) || !std::isfinite(mass)) throw fail("mass finite and > 0");
    if (material < 0 || material > 65535) throw fail("material in [0, 65535]");
    x.push_back(p);
    r.push_back(radius);
    m.push_back(mass);
    mat.push_back(static_cast<std::uint16_t>(material));
  }
  out.particles.add_many_with_mass(x, r, m, mat);
  return out;
}

inline Packing load_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error("packing file", path, "a readable file");
  return parse_packing(in, path);
}

}  // namespace pipedem::dem
