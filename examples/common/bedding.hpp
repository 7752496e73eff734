#pragma once
// The bed let come to rest around the pipe before the ground moves. A run built from a packing
// whose pipe's volume was emptied starts with a gap of up to a grain's radius around the pipe (the
// grains that reached into it were removed), and the grains above it fall onto the pipe first
// (docs/reverse_fault.md, "The start"). bed_in() lets the scene lie still, at least `min_s`, until
// it is at rest, and at most until the ground's start as built; then it moves that start to now
// (Simulator::start_ground_at) and writes the grains, with their contact springs, as a packing that
// starts at rest, and the pipe's shape and its contacts' springs beside it (coupling/pipe_start.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include <pipedem/pipedem.hpp>

namespace examples {

/// \brief At rest: kinetic energy ratio below 1e-4 and unbalanced force ratio below 0.02
/// (dem::rest_ratios), checked every 5 ms of simulated time. The pours' 1e-5 is not used: under
/// dashpots alone (no local damping) paper 000's ctest bed stays at 2e-5 to 1e-4 from 0.5 s to 1 s.
/// `observe` and `every` are the run's observer (run_until's). A resumed run goes on where it was
/// (the checkpoint holds the start); a signal leaves the simulator stopped(). An empty
/// `bedded_path` saves nothing.
template <class Sim, class Observe>
void bed_in(Sim& sim, double min_s, const Observe& observe, std::size_t every, const std::string& bedded_path,
            const pipedem::Vec3& lo_m, const pipedem::Vec3& hi_m) {
  const double check_s = 0.005, half_step = 0.5 * sim.soil.dt_s();
  const auto still = [&] { return sim.ground_start_s() > sim.time_s() + half_step; };
  if (!still()) return;  // resumed after the ground set off, or a start at zero
  while (still()) {
    const double next = check_s * (std::floor((sim.time_s() + half_step) / check_s) + 1.0);  // on the same grid after a resume
    sim.run_until(std::min(next, sim.ground_start_s()), observe, every);
    if (sim.stopped()) return;
    const auto [ke, unbalanced] = pipedem::dem::rest_ratios(sim.soil);
    std::printf("\rbedding in: t = %.3f s, kinetic energy ratio %.2e, unbalanced force ratio %.3f   ", sim.time_s(), ke, unbalanced);
    std::fflush(stdout);
    if (sim.time_s() >= min_s - half_step && ke < 1e-4 && unbalanced < 0.02) {
      if (still()) sim.start_ground_at(sim.time_s());
      if (bedded_path.empty()) {  // nothing saved: the scene builds its bed anew each time
        std::printf("\n  the ground sets off at t = %.3f s, the bed at rest\n", sim.time_s());
        return;
      }
      pipedem::dem::save_packing(bedded_path, sim.soil.particles, lo_m, hi_m, sim.soil.contact_springs());  // with the springs that hold it
      if constexpr (Sim::has_pipe)  // and the pipe as it bent it, with its contacts' springs
        pipedem::coupling::save_pipe_start(pipedem::coupling::pipe_start_path(bedded_path),
                                           {sim.pipe().displacements(), sim.pipe_contacts().springs()}, sim.soil.particles);
      std::printf("\n  the ground sets off at t = %.3f s, the bed at rest (its grains: %s)\n", sim.time_s(), bedded_path.c_str());
      return;
    }
  }
  std::printf("\n  the ground sets off at t = %.3f s (--settle-max), the bed not at rest\n", sim.time_s());
}

}  // namespace examples
