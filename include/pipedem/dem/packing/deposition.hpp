#pragma once
/// \file
/// \brief Deposition under gravity until the packing is at rest, and radius expansion to a target
/// porosity (PFC's method, paper 004) followed by settling.
#include <cmath>
#include <cstddef>
#include <functional>
#include <tuple>
#include <utility>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"
#include "pipedem/dem/packing/packing_measures.hpp"
#include "pipedem/io/stop_signal.hpp"

namespace pipedem::dem {

/// \brief When a packing counts as at rest. Both ratios are dimensionless: the kinetic energy over
/// the energy of lifting every grain by its radius, sum(m |g| r), and the mean unbalanced force over
/// the mean weight, sum |F_i| / sum m_i |g| (Yade's unbalancedForce divides by the mean contact
/// force instead; at rest under gravity the two are of one order).
struct SettleCriteria {
  double max_time_s = 5.0;                ///< give up after this much simulated time
  double kinetic_energy_ratio = 1e-4;
  double unbalanced_force_ratio = 0.02;
  double min_time_s = 0.0;                ///< settle at least this long (a cloud starts at rest)
  std::size_t check_every = 200;          ///< steps between checks
  void validate() const {
    check::positive("settle.max_time_s", max_time_s);
    check::positive("settle.kinetic_energy_ratio", kinetic_energy_ratio);
    check::positive("settle.unbalanced_force_ratio", unbalanced_force_ratio);
    check::non_negative("settle.min_time_s", min_time_s);
    check::positive("settle.check_every", static_cast<double>(check_every));
  }
};

struct SettleReport {
  double time_s = 0.0;  ///< simulated time spent settling
  std::size_t steps = 0;
  double start_time_s = 0.0;  ///< the soil's time when settling began [s]
  double kinetic_energy_ratio = 0.0, unbalanced_force_ratio = 0.0;
  bool converged = false;
  bool stopped = false;  ///< a stop signal ended it early (io::install_stop_handlers())
};

/// The two ratios of SettleCriteria for the soil's present state.
template <class SoilT>
std::pair<double, double> rest_ratios(const SoilT& soil) {
  const auto& p = soil.particles;
  const double g = soil.gravity_mps2.norm();
  double lift = 0.0, weight = 0.0, unbalanced = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    lift += p.mass_kg[k] * g * p.radius_m[k];
    weight += p.mass_kg[k] * g;
    unbalanced += p.force_n.col(k).norm();
  }
  return {p.kinetic_energy_j() / lift, unbalanced / weight};
}

/// \brief Step until the soil is at rest by `c` or max_time_s has passed. `step()` advances one
/// step (the soil's own by default; a coupled simulator's for a scene with a pipe); `progress`
/// sees the report at every check. After io::install_stop_handlers(), SIGINT or SIGTERM ends it at
/// the next check, with `stopped` set.
/// To go on with a settling stopped at one of its checks, read the soil's state back (a checkpoint
/// written in `progress` or after the return: dem/soil_checkpoint.hpp) and give that check's report
/// as `from`: the run continues as if it had never stopped, bit for bit. A report with no steps
/// starts afresh.
template <class SoilT, class Step, class Progress>
SettleReport settle(SoilT& soil, const SettleCriteria& c, Step&& step, Progress&& progress, SettleReport from = {}) {
  c.validate();
  if (!(soil.gravity_mps2.norm() > 0.0)) throw input_error("gravity_mps2 (norm)", soil.gravity_mps2.norm(), "> 0 to settle under gravity");
  SettleReport r = from;
  r.stopped = false;
  if (r.steps == 0) r.start_time_s = soil.time_s();
  while (true) {
    for (std::size_t k = 0; k < c.check_every; ++k) step();
    r.steps += c.check_every;
    r.time_s = soil.time_s() - r.start_time_s;
    std::tie(r.kinetic_energy_ratio, r.unbalanced_force_ratio) = rest_ratios(soil);
    r.converged = r.time_s >= c.min_time_s && r.kinetic_energy_ratio < c.kinetic_energy_ratio &&
                  r.unbalanced_force_ratio < c.unbalanced_force_ratio;
    progress(r);
    r.stopped = io::stop_signal() != 0;
    if (r.converged || r.stopped || r.time_s >= c.max_time_s) return r;
  }
}
template <class SoilT, class Step>
SettleReport settle(SoilT& soil, const SettleCriteria& c, Step&& step) {
  return settle(soil, c, std::forward<Step>(step), [](const SettleReport&) {});
}
template <class SoilT>
SettleReport settle(SoilT& soil, const SettleCriteria& c) {
  return settle(soil, c, [&] { soil.step(); });
}

/// \brief How radius expansion proceeds.
struct ExpansionSettings {
  double target_porosity = 0.41;     ///< of the box the walls enclose (paper 004: 0.41)
  int stages = 100;                  ///< equal steps of solid volume
  std::size_t steps_per_stage = 60;  ///< relaxation steps without gravity after each growth
  int final_relaxations = 20;        ///< rounds of steps_per_stage steps after the last growth
  void validate() const {
    check::in_range("expansion.target_porosity", target_porosity, 0.26, 0.99, "[0.26, 0.99) (0.26 is the densest sphere packing)");
    check::positive("expansion.stages", stages);
    check::positive("expansion.steps_per_stage", static_cast<double>(steps_per_stage));
    check::non_negative("expansion.final_relaxations", final_relaxations);
  }
};

/// \brief Where a radius expansion stands after a stage or a relaxation round: what a checkpoint
/// taken there needs, with the soil's state, to go on.
struct ExpansionProgress {
  int stages_done = 0;          ///< growth stages completed
  int rounds_done = 0;          ///< final relaxation rounds completed
  double start_solid_m3 = 0.0;  ///< the spheres' volume before the first growth (each stage's target is reckoned from it)
  bool stopped = false;         ///< a stop signal ended the expansion here
};

/// \brief Grow every radius by one factor per stage, at constant density, until the spheres fill
/// 1 - target_porosity of the box [lo, hi] (which walls must enclose), relaxing without gravity
/// after each stage; the step is estimated again for the grown spheres. Each growth stores elastic
/// energy in the new overlaps (far more than gravity would: 2 r (f - 1) against m g / k_n), which the
/// relaxation turns into motion: velocities are zeroed at the start of each stage and of each final
/// relaxation round (kinetic damping), so that the energy leaves even where local damping alone
/// would not take it (a grain flying free). Expand without friction to reach a dense target (the
/// jamming density of frictional spheres is about 0.55-0.6 solid) and switch it on afterwards.
/// Gravity is restored at the end; settle() then brings the packing to rest under it. Returns the
/// porosity reached in the box.
/// `step()` advances one step (the soil's own by default; a coupled simulator's to expand around a
/// pipe held still); `at_end(progress)` sees where it stands after each stage and each round (a
/// checkpoint may be written there). After io::install_stop_handlers(), SIGINT or SIGTERM ends it
/// after the stage or round it is in, its last progress `stopped`. To go on from a checkpoint taken
/// at one of those ends, read the soil's state back and give that progress as `from`: the growth
/// continues as if it had never stopped, bit for bit.
template <class SoilT, class Step, class AtEnd>
double expand_radii(SoilT& soil, const Vec3& lo, const Vec3& hi, const ExpansionSettings& e, Step&& step, AtEnd&& at_end,
                    ExpansionProgress from = {}) {
  e.validate();
  const Vec3 g = soil.gravity_mps2;
  soil.gravity_mps2.setZero();
  auto solid = [&] {
    double v = 0.0;
    for (std::size_t i = 0; i < soil.particles.size(); ++i) v += std::pow(soil.particles.radius_m[static_cast<Eigen::Index>(i)], 3);
    return 4.0 / 3.0 * pi * v;
  };
  ExpansionProgress at = from;
  at.stopped = false;
  if (at.stages_done == 0 && at.rounds_done == 0) at.start_solid_m3 = solid();
  const double start = at.start_solid_m3, target = (1.0 - e.target_porosity) * (hi - lo).prod();
  if (!(target > start)) throw input_error("expansion.target_porosity", e.target_porosity, "below the cloud's porosity " + std::to_string(1.0 - start / (hi - lo).prod()));
  auto end_of = [&] {  // a stage or a round is over
    at.stopped = io::stop_signal() != 0;
    at_end(std::as_const(at));
    return at.stopped;
  };
  bool stopped = false;
  for (int s = at.stages_done + 1; s <= e.stages && !stopped; ++s) {
    const double want = start + (target - start) * s / e.stages;
    soil.particles.scale_radii(std::cbrt(want / solid()));
    soil.particles.velocity_mps.setZero();
    soil.particles.spin_radps.setZero();
    soil.time_step.time_step_s = 0.0;
    soil.particles_changed();
    for (std::size_t k = 0; k < e.steps_per_stage; ++k) step();
    at.stages_done = s;
    stopped = end_of();
  }
  for (int round = at.rounds_done; round < e.final_relaxations && !stopped; ++round) {
    soil.particles.velocity_mps.setZero();
    soil.particles.spin_radps.setZero();
    for (std::size_t k = 0; k < e.steps_per_stage; ++k) step();
    at.rounds_done = round + 1;
    stopped = end_of();
  }
  soil.gravity_mps2 = g;
  return porosity(soil.particles, lo, hi);
}
template <class SoilT, class Step>
double expand_radii(SoilT& soil, const Vec3& lo, const Vec3& hi, const ExpansionSettings& e, Step&& step) {
  return expand_radii(soil, lo, hi, e, std::forward<Step>(step), [](const ExpansionProgress&) {});
}
template <class SoilT>
double expand_radii(SoilT& soil, const Vec3& lo, const Vec3& hi, const ExpansionSettings& e) {
  return expand_radii(soil, lo, hi, e, [&] { soil.step(); });
}

}  // namespace pipedem::dem
