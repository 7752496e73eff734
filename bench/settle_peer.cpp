// The peers' settle scene, timed as ../shared/peers/compare.sh calls it:
//   settle_peer --pts pts_N.txt --settle 10000 --steps 2000
// Prints us/particle-step (timed steps only) and contacts/particle (particle-particle contacts at
// the end). Honours OMP_NUM_THREADS.
#include <chrono>
#include <cstdio>
#include <string>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "../examples/settle/settle_scene.hpp"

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
    std::printf("PIPEDEM N=%zu threads=%d steps=%zu wall=%.3f s rebuilds_timed=%zu candidates/particle=%.2f wall_pairs=%zu us/particle-step=%.4f contacts/particle=%.3f\n",
                soil.particles.size(), threads, timed, wall, soil.rebuild_count() - rebuilds,
                static_cast<double>(soil.particle_contacts().size()) / static_cast<double>(soil.particles.size()), soil.wall_contacts().size(),
                wall / static_cast<double>(timed) / static_cast<double>(soil.particles.size()) * 1e6,
                settle::contacts_per_particle(soil));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "settle_peer: %s\n", e.what());
    return 1;
  }
  return 0;
}
