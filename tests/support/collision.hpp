#pragma once
// Two equal spheres meeting head-on along x; the start and end of contact are found by linear
// interpolation between steps, not by counting steps (REFERENCES.md, "How to check").
#include <pipedem/pipedem.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace pipedem::test {

struct CollisionResult {
  double restitution = 0;    ///< separation speed after / approach speed before
  double duration_s = 0;     ///< interpolated end - interpolated start
  double max_overlap_m = 0;
  double max_force_n = 0;
  double energy_ratio = 0;   ///< kinetic energy after / before
};

/// \brief Head-on collision of two spheres (radius r, mass m) at relative speed v, step dt. The
/// contact starts a fraction `phase` into a step. With `end_by_force` the contact ends where
/// force_of(overlap, overlap_rate) reaches zero (the "no tension" convention), else where the
/// overlap does.
template <class SoilT>
CollisionResult collide(SoilT soil, double r, double m, double v, double dt, double phase, bool end_by_force,
                        const std::function<double(double, double)>& force_of) {
  soil.gravity_mps2.setZero();
  soil.time_step.time_step_s = dt;
  soil.warn = [](const std::string&) {};
  const double gap = v * dt * (3.0 + phase);
  soil.particles.add_with_mass(Vec3(-r - 0.5 * gap, 0, 0), r, m, Vec3(0.5 * v, 0, 0));
  soil.particles.add_with_mass(Vec3(r + 0.5 * gap, 0, 0), r, m, Vec3(-0.5 * v, 0, 0));
  const double e0 = soil.particles.kinetic_energy_j();
  soil.prepare();
  auto overlap = [&] { return 2 * r - (soil.particles.position_m(0, 1) - soil.particles.position_m(0, 0)); };
  auto rate = [&] { return soil.particles.velocity_mps(0, 0) - soil.particles.velocity_mps(0, 1); };
  CollisionResult out;
  double t_start = -1, t_end = -1;
  double ov_prev = overlap(), f_prev = -1;
  for (int k = 0; k < 10000000 && t_end < 0; ++k) {
    const double t_prev = soil.time_s();
    soil.step();
    const double ov = overlap();
    const double f = ov > 0 ? force_of(ov, rate()) : -1.0;
    out.max_overlap_m = std::max(out.max_overlap_m, ov);
    out.max_force_n = std::max(out.max_force_n, std::abs(soil.particles.force_n(0, 0)));
    if (t_start < 0 && ov_prev <= 0 && ov > 0) t_start = t_prev + dt * (-ov_prev) / (ov - ov_prev);
    if (t_start >= 0 && ov_prev > 0) {
      if (end_by_force && f_prev > 0 && f <= 0) t_end = t_prev + dt * f_prev / (f_prev - f);
      if (!end_by_force && ov <= 0) t_end = t_prev + dt * ov_prev / (ov_prev - ov);
    }
    ov_prev = ov;
    f_prev = f;
  }
  soil.run(5);  // the contact is over: velocities no longer change (no tension), or are free
  out.duration_s = t_end - t_start;
  out.restitution = -rate() / v;
  out.energy_ratio = soil.particles.kinetic_energy_j() / e0;
  return out;
}

}  // namespace pipedem::test
