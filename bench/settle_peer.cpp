// The peers' settle scene, timed as ../shared/peers/compare.sh calls it:
//   settle_peer --pts pts_N.txt --settle 10000 --steps 2000
// Prints us/particle-step (timed steps only) and contacts/particle (particle-particle contacts at
// the end), and state=<hash> of the final positions and velocities in id order, so that two builds
// or thread counts can be checked for the same bits, and fma=1 when it was built with FMA (the
// settle_peer_fma target). Honours OMP_NUM_THREADS.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "../examples/settle/settle_scene.hpp"

#if defined(__FMA__)
constexpr int built_with_fma = 1;
#else
constexpr int built_with_fma = 0;
#endif

/// FNV-1a over the bytes of every particle's position and velocity, in the order of the ids.
std::uint64_t state_hash(const pipedem::dem::ParticleSet& p) {
  std::vector<pipedem::index_t> by_id(static_cast<std::size_t>(p.size()));
  for (pipedem::index_t k = 0; k < p.size(); ++k) by_id[p.id[k]] = k;
  std::uint64_t h = 1469598103934665603ull;
  for (const auto k : by_id)
    for (int a = 0; a < 3; ++a)
      for (const double x : {p.position_m(a, k), p.velocity_mps(a, k)}) {
        unsigned char b[sizeof x];
        std::memcpy(b, &x, sizeof x);
        for (const unsigned char c : b) h = (h ^ c) * 1099511628211ull;
      }
  return h;
}

int main(int argc, char** argv) {
  std::string pts;
  std::size_t settle_steps = 10000, timed = 2000;
  int lattice = 14;
  double skin_m = 0.0;  // 0: the scene's default (0.2 r)
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string k = argv[a], v = argv[a + 1];
    if (k == "--pts") pts = v;
    else if (k == "--settle") settle_steps = std::stoul(v);
    else if (k == "--steps") timed = std::stoul(v);
    else if (k == "--n") lattice = std::stoi(v);
    else if (k == "--skin") skin_m = std::stod(v);
  }
  try {
    settle::Soil soil;
    const double side = pts.empty() ? settle::make_lattice(soil, lattice) : settle::load_points(soil, pts);
    settle::configure(soil, side);
    soil.warn = [](const std::string&) {};
    if (skin_m > 0.0) soil.search.skin = skin_m;
    soil.run(settle_steps);
    const std::size_t rebuilds = soil.rebuild_count();
    const auto t0 = std::chrono::steady_clock::now();
    soil.run(timed);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int threads = 1;
#if defined(_OPENMP)
    threads = omp_get_max_threads();
#endif
    std::printf("PIPEDEM N=%zu threads=%d steps=%zu wall=%.3f s rebuilds_timed=%zu candidates/particle=%.2f wall_pairs=%zu us/particle-step=%.4f contacts/particle=%.3f state=%016llx fma=%d\n",
                soil.particles.size(), threads, timed, wall, soil.rebuild_count() - rebuilds,
                static_cast<double>(soil.particle_contacts().size()) / static_cast<double>(soil.particles.size()), soil.wall_contacts().size(),
                wall / static_cast<double>(timed) / static_cast<double>(soil.particles.size()) * 1e6,
                settle::contacts_per_particle(soil), static_cast<unsigned long long>(state_hash(soil.particles)), built_with_fma);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "settle_peer: %s\n", e.what());
    return 1;
  }
  return 0;
}
