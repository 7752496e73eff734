#pragma once
/// \file
/// \brief Packings saved to and loaded from a text file, so that a scene's packing is built once and
/// reused. Format (one record per line, SI units, '#' starts a comment line):
///
///     pipedem-packing 1
///     box <lo_x> <lo_y> <lo_z> <hi_x> <hi_y> <hi_z>
///     count <n>
///     <x> <y> <z> <radius> <mass> <material>      (n lines)
///
/// Version 2 (written when the packing keeps its contact springs, dem/contact_springs.hpp) goes on
/// after the particles with
///
///     contacts <m>
///     <a> <b> <spring x y z> <rolling x y z>      (m lines: particle rows a < b, counted from 0)
///     wall_contacts <k>
///     <a> <normal x y z> <point x y z> <spring x y z> <rolling x y z>      (k lines)
///
/// A packing read back numbers its particles' ids by row, so the springs' ids are rows.
#include <cmath>
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <vector>
#include <sstream>
#include <string>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"
#include "pipedem/dem/contact_springs.hpp"
#include "pipedem/dem/particle_set.hpp"
#include "pipedem/io/atomic_file.hpp"

namespace pipedem::dem {

/// A packing: spheres at rest, the box they were packed in, and (if it was saved with them) the
/// springs of the contacts that held them, by particle id (the row in the file).
struct Packing {
  ParticleSet particles;
  Vec3 lo_m = Vec3::Zero(), hi_m = Vec3::Zero();
  ContactSprings springs{};
};

/// \brief Write the particles' positions, radii, masses and materials with round-trip precision
/// (under a temporary name, renamed when complete), and the contact springs among them if given
/// (a soil's contact_springs(): version 2; the springs of particles not in `p` are left out).
inline void save_packing(const std::string& path, const ParticleSet& p, const Vec3& lo_m, const Vec3& hi_m,
                         const ContactSprings& springs = {}) {
  io::AtomicFile f(path);
  auto& o = f.stream();
  o.precision(17);
  o << "pipedem-packing " << (springs.empty() ? 1 : 2) << "\nbox " << lo_m.x() << ' ' << lo_m.y() << ' ' << lo_m.z() << ' ' << hi_m.x() << ' ' << hi_m.y() << ' '
    << hi_m.z() << "\ncount " << p.size() << '\n';
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    o << p.position_m(0, k) << ' ' << p.position_m(1, k) << ' ' << p.position_m(2, k) << ' ' << p.radius_m[k] << ' '
      << p.mass_kg[k] << ' ' << p.material[i] << '\n';
  }
  if (!springs.empty()) {
    auto row_of = p.indices_by_id();
    const auto put = [&](const Vec3& v) { o << ' ' << v.x() << ' ' << v.y() << ' ' << v.z(); };
    const auto known = [&](id_t id) { return row_of.count(id) > 0; };
    o << "contacts " << std::count_if(springs.pairs.begin(), springs.pairs.end(), [&](const PairSpring& s) { return known(s.a) && known(s.b); })
      << '\n';
    for (const PairSpring& s : springs.pairs) {
      if (!known(s.a) || !known(s.b)) continue;
      const std::size_t a = row_of[s.a], b = row_of[s.b];
      const double sign = a < b ? 1.0 : -1.0;  // rows a < b: else the springs of b against a
      o << std::min(a, b) << ' ' << std::max(a, b);
      put(sign * s.spring_m);
      put(sign * s.rolling_rad);
      o << '\n';
    }
    o << "wall_contacts " << std::count_if(springs.walls.begin(), springs.walls.end(), [&](const WallSpring& s) { return known(s.particle); })
      << '\n';
    for (const WallSpring& s : springs.walls) {
      if (!known(s.particle)) continue;
      o << row_of[s.particle];
      put(s.wall_normal);
      put(s.wall_point_m);
      put(s.spring_m);
      put(s.rolling_rad);
      o << '\n';
    }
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
  const bool read = next();
  const bool with_springs = read && line.rfind("pipedem-packing 2", 0) == 0;
  if (!read || (line.rfind("pipedem-packing 1", 0) != 0 && !with_springs)) throw fail("'pipedem-packing 1' or 'pipedem-packing 2'");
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
  if (!with_springs) return out;
  // a section's count line, then its records: a row in [0, n) and the given count of numbers
  const auto section = [&](const char* name, std::size_t numbers, auto&& take) {
    const std::string form = std::string("'") + name + " count'";
    if (!next()) throw fail(form);
    std::istringstream head(line);
    long long count = -1;
    head >> word >> count;
    if (!head || word != name || count < 0 || count > 1'000'000'000) throw fail(form + " with 0 <= count <= 1e9");
    for (long long k = 0; k < count; ++k) {
      if (!next()) throw fail(std::to_string(count) + " " + name + " lines, found " + std::to_string(k));
      std::istringstream s(line);
      long long row = -1;
      s >> row;
      std::vector<double> v(numbers);
      for (double& d : v) s >> d;
      if (!s) throw fail(std::string("a particle row and ") + std::to_string(numbers) + " numbers");
      if (row < 0 || row >= n) throw fail("a particle row in [0, " + std::to_string(n) + ")");
      for (const double d : v)
        if (!std::isfinite(d)) throw fail("finite numbers");
      take(static_cast<id_t>(row), v);
    }
  };
  const auto vec = [](const std::vector<double>& v, std::size_t k) { return Vec3(v[k], v[k + 1], v[k + 2]); };
  section("contacts", 7, [&](id_t a, const std::vector<double>& v) {
    const double b = v[0];
    if (!(b > static_cast<double>(a) && b < static_cast<double>(n) && b == std::floor(b))) throw fail("a second particle row b with a < b < " + std::to_string(n));
    out.springs.pairs.push_back({a, static_cast<id_t>(b), vec(v, 1), vec(v, 4)});
  });
  section("wall_contacts", 12, [&](id_t a, const std::vector<double>& v) {
    const Vec3 normal = vec(v, 0);
    if (!(std::abs(normal.norm() - 1.0) < 1e-9)) throw fail("a unit wall normal");
    out.springs.walls.push_back({a, normal, vec(v, 3), vec(v, 6), vec(v, 9)});
  });
  return out;
}

inline Packing load_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error("packing file", path, "a readable file");
  return parse_packing(in, path);
}

}  // namespace pipedem::dem
