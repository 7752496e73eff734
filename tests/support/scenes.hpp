#pragma once
// Small scenes shared by tests: a jittered lattice in a box (the peers' settle scene, scaled).
#include <pipedem/pipedem.hpp>

#include <cstring>
#include <random>

namespace pipedem::test {

/// n x n x 2n spheres on a jittered cubic lattice (spacing 2.2 r_max), radii uniform in
/// [r_min, r_max], in a box open at the top. Returns the box size.
template <class SoilT>
Vec3 lattice(SoilT& soil, int n, double r_min, double r_max, unsigned seed = 1, bool with_walls = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.09, 0.09), rad(r_min, r_max), spin(-1.0, 1.0);
  const double a = 2.2 * r_max;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 2 * n; ++k) {
        const Vec3 x(a * (i + 0.5) + jitter(rng) * r_max, a * (j + 0.5) + jitter(rng) * r_max, a * (k + 0.5));
        soil.particles.add(x, rad(rng), 2500.0, Vec3(0.1 * spin(rng), 0.1 * spin(rng), 0.0));
      }
  const Vec3 size(a * n, a * n, a * 2 * n * 1.2);
  if (with_walls) soil.walls = walls::box(Vec3::Zero(), size, 0b011111);
  return size;
}

/// Every particle a velocity with components uniform in [-v, v] m/s (seeded), so that grains
/// collide everywhere, not only where a falling lattice lands.
template <class SoilT>
void random_velocities(SoilT& soil, double v_mps, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> speed(-v_mps, v_mps);
  for (Eigen::Index i = 0; i < soil.particles.velocity_mps.cols(); ++i)
    soil.particles.velocity_mps.col(i) = Vec3(speed(rng), speed(rng), speed(rng));
}

}  // namespace pipedem::test

namespace pipedem::test {
/// Bitwise equality of two matrices, reported as one bool (doctest would print them whole).
inline bool same_bits(const Mat3X& a, const Mat3X& b) {
  return a.cols() == b.cols() && std::memcmp(a.data(), b.data(), sizeof(double) * 3 * a.cols()) == 0;
}

/// Columns of m (a per-particle array of `soil`) in the order of the permanent ids, so that runs
/// that reordered their particles differently can be compared.
template <class SoilT>
Mat3X by_id(const SoilT& soil, const Mat3X& m) {
  Mat3X out(3, m.cols());
  for (Eigen::Index k = 0; k < m.cols(); ++k) out.col(soil.particles.id[static_cast<std::size_t>(k)]) = m.col(k);
  return out;
}
}  // namespace pipedem::test
