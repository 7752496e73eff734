// Paper 001's scene, scaled: a pipe (5 cm, 16 beam elements, Newmark) buried in DEM grains (linear
// springs and dashpots, Coulomb friction, Iwashita-Oda rolling resistance) across a strike-slip
// fault normal to it at mid-length. The soil is periodic along the strike (y); the basement and the
// end walls of each half move along y at 5 cm/s in opposite directions, and the pipe's ends with
// them.
//
//   strike_slip [--length 0.8] [--width 0.3] [--height 0.15] [--grain-d 0.015] [--slip 0.05]
//               [--pipe-modulus 1e7] [--rolling-alpha 0.1] [--packing FILE] [--seed 7]
//               [--dt-fraction 0.4] [--beam-every N] [--settle-max 0] [--checkpoint-every S] [--resume CHECKPOINT]
//               [--out out/strike_slip] [--threads N] [--check] [--check-error] [--small-displacement] [--scale-springs] [--full]
//               [--dry-run]
//
// --dry-run prints the parameters, once checked, and stops before the pour.
//
// --scale-springs scales the springs and dashpots from the paper's 1 cm grains to --grain-d (kn, kt
// as d, cn, ct as d^2, k_r as d^3), so that the soil is the same continuum at any grain size
// (spring_scale()); without it they are as printed, and a coarser grain is a softer soil.
//
// --small-displacement takes paper 001's linear pipe (F = K u + C u' + M u'', its eq. 3) instead of
// the corotational beam: no stretching from the S the slip bends the held pipe into.
//
// --check-error runs the scene again on the same packing at half the step with the pipe stepped
// every DEM step (the reference of bench/coupled_accuracy.sh) and prints the key numbers' relative
// differences: this run's error estimate for its step and subcycling.
//
// --checkpoint-every writes <out>/checkpoint.bin every S seconds of simulated time (replacing it).
// SIGINT or SIGTERM (Ctrl-C) stops the run at the end of a step: the outputs so far and
// <out>/checkpoint.bin are written and the program exits with 128 + the signal's number.
// --resume continues from such a checkpoint, with the same scene options and packing (the state
// comes from the file, with the observer's series, peaks and frame list: the outputs are those of a
// run never stopped, in this --out or another).
// A stop signal during the pour writes <out>/pour_checkpoint.bin (also every S seconds of the pour's
// simulated time with --checkpoint-every); --resume with it goes on with the pour, then the run.
//
// --dt-fraction is the step as a fraction of the estimated stable limit; --beam-every the DEM steps
// per pipe step (0, the default: chosen from the contact stiffness). bench/coupled_accuracy.sh
// sweeps both against the finest run.
//
// --full is the paper's 80 x 30 cm box, 29.5 cm of 1 cm grains (the particle count follows from the
// porosity: about 80,000; the paper's 115,000 do not fit, REFERENCES.md). Key numbers: peak tensile
// over peak compressive strain (paper: about 1.22), the slope of the largest pipe-particle force
// against slip and how linear it is (paper: linear). --check exits non-zero unless the peak tension
// exceeds the peak compression by at least 10 % and the largest force at the full slip is at least
// 10 % above the one at half of it.
#include <cstdio>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <optional>
#include <sstream>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "../common/bedding.hpp"
#include "../common/checkpoints.hpp"
#include "../common/cli.hpp"
#include "../common/frames.hpp"


namespace {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
using Rolling = contact::IwashitaOdaRolling;
using Soil = dem::Soil<Law, Rolling, integrate::VelocityVerlet, search::VerletCells, none, walls::Periodic<1>>;
using Pipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::Corotational, beam::Newmark>;
// --small-displacement: paper 001's own pipe, a linear system F = K u + C u' + M u'' (its eq. 3),
// which carries no stretching from the S the slip bends it into
using SmallPipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::SmallDisplacement, beam::Newmark>;
// --energy: the same soil with its energy account (dem::TrackEnergy; about 1.8x the DEM's cost)
using TrackedSoil = dem::Soil<Law, Rolling, integrate::VelocityVerlet, search::VerletCells, none, walls::Periodic<1>, dem::TrackEnergy>;
// deposition only: the same springs without dashpots, local damping instead (the state at rest
// matters, not how it got there)
using DepositionSoil = dem::Soil<Law, Rolling, integrate::LocalDamping<>, search::VerletCells, none, walls::Periodic<1>>;

struct Options {
  double length_m = 0.8, width_m = 0.3, height_m = 0.15, grain_d_m = 0.015, slip_m = 0.05;
  double pipe_modulus_pa = 1.0e7, rolling_alpha = 0.1, dt_fraction = 0.4;
  int beam_every = 0;
  /// the ground still, the pipe in place, 0.05 s and then until the bed is at rest (examples::bed_in),
  /// at most this long [s]; 0 (the default): the fixed start at 0.05 s
  double settle_max_s = 0.0;
  unsigned packing_seed = 7;  ///< the random cloud's seed (an ensemble of packings: bench/diameter_sweep.sh)
  std::string packing, out = "out/strike_slip";
  examples::CheckpointOptions checkpoints;
  bool check = false, check_error = false, energy = false, dry_run = false;
  bool small_displacement = false;  ///< the paper's linear pipe instead of the corotational one
  /// the springs and dashpots scaled from the paper's 1 cm grains to --grain-d, so that the soil is
  /// the same continuum at any grain size (spring_scale() says how); off: as printed
  bool scale_springs = false;
};

// paper 001, table 1
constexpr double grain_density = 2500.0, slip_rate = 0.05, pipe_d = 0.05;
// not given in the paper: wall 5 mm, density 1400 kg/m^3 (a polymer pipe; REFERENCES.md: the
// printed modulus 1e4 Pa cannot be the pipe's, 1e7 Pa by default)
constexpr double pipe_t = 0.005, pipe_density = 1400.0;
constexpr int elements = 16;

/// \brief The factor the paper's springs take at grain size d under --scale-springs (1 otherwise):
/// s = d / 1 cm. A packing of spheres with contact springs kn has a modulus of order kn / d (each
/// grain a spring of kn over a length d, on an area d^2), so with the springs as printed, finer
/// grains make a stiffer soil, and a sweep in d changes the material as well as the resolution.
/// With kn and kt times s, the modulus stays the paper's; with cn and ct times s^2 (sqrt(m k) goes
/// as d^2) the restitution does; with k_r times s^3 the rolling spring keeps its ratio to kn r^2;
/// the overlap under a stress sigma, sigma d^2 / kn over d, stays sigma over the modulus. What is
/// left that changes with d is the grains' count across the pipe: the resolution.
double spring_scale(const Options& o) { return o.scale_springs ? o.grain_d_m / 0.01 : 1.0; }

Law paper_law(const Options& o) {
  const double s = spring_scale(o);
  Law law;
  law.normal_stiffness_npm = 1.0e2 * s;
  law.tangential_stiffness_npm = 3.0e1 * s;
  law.normal_damping_nspm = 0.30 * s * s;
  law.tangential_damping_nspm = 0.17 * s * s;
  law.friction_coefficient = 0.5;
  law.no_tension = true;  // "the effects of tension are not considered"
  return law;
}
// k_r 30 N m/rad as printed (it sets the time step, REFERENCES.md); alpha is not given (an option);
// B in M_max = alpha B F_n is taken as the mean radius of the pair (the paper says "contact area",
// which cannot be: REFERENCES.md)
Rolling paper_rolling(const Options& o) {
  return {.rolling_stiffness_nm_per_rad = 30.0 * std::pow(spring_scale(o), 3), .coefficient = o.rolling_alpha};
}

template <class S>
S make_soil(const Options& o) {
  S soil;
  soil.law = paper_law(o);
  soil.rolling = paper_rolling(o);
  soil.periodic = {-0.5 * o.width_m, 0.5 * o.width_m};
  soil.warn = [](const std::string& s) { std::printf("note: %s\n", s.c_str()); };
  return soil;
}

double pipe_z(const Options& o) { return 0.5 * o.height_m; }
constexpr unsigned ends_and_floor = (1u << walls::x_low) | (1u << walls::x_high) | (1u << walls::z_low);

/// Random cloud, sedimentation under gravity (the contact springs and friction, local damping
/// instead of the dashpots, no rolling resistance: the state at rest matters, not its history), the grains above the ground's height and inside the
/// pipe's volume removed; saved to out/packing.txt.
dem::Packing build_packing(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto soil = make_soil<DepositionSoil>(o);
  soil.law.normal_damping_nspm = soil.law.tangential_damping_nspm = 0.0;
  // nor the rolling spring, which would set a step about 100x below the springs' own
  soil.rolling.rolling_stiffness_nm_per_rad = 0.0;
  soil.integrator.coefficient = 0.7;
  const Vec3 lo(0, -0.5 * o.width_m, 0), hi(o.length_m, 0.5 * o.width_m, o.height_m);
  // the soft springs (kn 100 N/m) settle the grains to a solid fraction of about 0.82 (measured)
  const double cloud_fraction = 0.35, settled_fraction = 0.85;
  const Vec3 cloud_hi(hi.x(), hi.y(), o.height_m * settled_fraction / cloud_fraction);
  soil.walls = walls::box(lo, cloud_hi, ends_and_floor);
  dem::CloudSettings cloud{.lo_m = lo, .hi_m = cloud_hi, .solid_fraction = cloud_fraction, .density_kgm3 = grain_density, .seed = o.packing_seed};
  const auto c = dem::random_cloud(soil.particles, dem::SizeDistribution::monodisperse(o.grain_d_m), cloud);
  std::printf("packing: %zu grains of %.0f mm in a cloud of %.2f x %.2f x %.2f m (periodic along y)\n", c.placed, 1e3 * o.grain_d_m,
              o.length_m, o.width_m, cloud_hi.z());
  examples::PourCheckpoints checkpoints(soil, o.checkpoints, examples::pour_checkpoint_path(o.out));
  auto report = examples::settle_progress(0.05);
  const auto r = dem::settle(soil, {.max_time_s = 2.0, .kinetic_energy_ratio = 1e-5, .unbalanced_force_ratio = 0.05, .min_time_s = 0.3},
                             [&] { soil.step(); }, [&](const dem::SettleReport& s) { report(s), checkpoints.observe(s); }, checkpoints.from());
  checkpoints.save_if_stopped(r, "while the packing was built");
  std::printf("\n  deposited in %.2f s (%zu steps of %.3g s)%s\n", r.time_s, r.steps, soil.dt_s(), r.converged ? "" : " (not fully at rest)");
  const double coordination = dem::coordination_number(soil);
  auto& p = soil.particles;
  p.erase_if([&](index_t i) { return p.position_m(2, i) > o.height_m; });
  dem::remove_inside(p, {Vec3(0, 0, pipe_z(o)), Vec3(1, 0, pipe_z(o)), 0.5 * pipe_d});
  const double n = dem::porosity(p, Vec3(lo.x() + 0.05, lo.y(), 0.01), Vec3(hi.x() - 0.05, hi.y(), pipe_z(o) - 0.5 * pipe_d - 0.01));
  std::printf("  ground: %zu grains, porosity %.3f below the pipe, coordination %.2f, %.0f s\n", p.size(), n, coordination,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  dem::save_packing(o.out + "/packing.txt", p, lo, hi);
  checkpoints.done();
  return dem::load_packing(o.out + "/packing.txt");  // as a run with --packing reads it: the same bits either way
}

/// The extreme fibre strains along the pipe (crown, invert and both springlines), over all of it
/// or within `half_span_m` of the fault.
struct StrainPeaks {
  double tension = 0, tension_x = 0, compression = 0, compression_x = 0;
};
template <class PipeT>
StrainPeaks strain_peaks(const PipeT& pipe, double fault_x_m, double half_span_m) {
  StrainPeaks s;
  for (const auto& q : beam::pipe_profile(pipe)) {
    if (std::abs(q.x_m - fault_x_m) > half_span_m) continue;
    for (double e : {q.crown_strain, q.invert_strain, q.springline_plus_y_strain, q.springline_minus_y_strain}) {
      if (e > s.tension) s.tension = e, s.tension_x = q.x_m;
      if (e < s.compression) s.compression = e, s.compression_x = q.x_m;
    }
  }
  return s;
}
/// The largest particle force on one pipe node [N] (paper 001 fig. 6).
template <class S>
double max_node_force(const S& s) {
  const auto& f = s.pipe_loads();
  double m = 0;
  for (Eigen::Index k = 0; k < f.size() / 6; ++k) m = std::max(m, f.template segment<3>(6 * k).norm());
  return m;
}

/// What one run gives: the key numbers at the full slip, and the exit code (0, or 128 + the stop
/// signal that ended it early).
struct RunResult {
  int exit_code = 0;
  double ratio = 0, tension = 0, compression = 0, force_slope = 0, force_at_end = 0, force_at_half = 0;
  double energy_error = -1;  ///< |balance error| over the larger of work in and dissipated (--energy), else -1
};

/// The coupled run on a packing: set-up, the slip with its observers and outputs, the key numbers.
template <class SoilT, class PipeT>
RunResult run_scene(const Options& o, const dem::Packing& packing, std::chrono::steady_clock::time_point t0) {
  using Sim = Simulator<SoilT, PipeT, ground::StrikeSlip>;
  SoilT soil = make_soil<SoilT>(o);
  soil.particles = packing.particles;
  soil.adopt_contact_springs(packing.springs);  // a bedded packing's (bed_in); none in its pour's packing.txt
  soil.time_step.recommended_fraction = o.dt_fraction;  // the step taken when none is given
  const double settle_s = 0.05, x_f = 0.5 * o.length_m;
  // the offset is of the +x block relative to the -x one; each moves half of it (paper: both halves at 5 cm/s)
  // the start at the latest (--settle-max); examples::bed_in moves it earlier once the bed is at rest
  const ground::StrikeSlip fault{x_f, 90.0, ground::Ramp{2 * slip_rate, o.slip_m, std::max(settle_s, o.settle_max_s)}, ground::MovingBlock::both};
  Sim sim(soil);
  sim.set_ground(fault, packing.lo_m, Vec3(packing.hi_m.x(), packing.hi_m.y(), packing.hi_m.z() + 0.1), ends_and_floor);
  const beam::LinearElastic material{o.pipe_modulus_pa, 0.3, pipe_density};
  auto model = beam::Model::straight(Vec3(0, 0, pipe_z(o)), Vec3(o.length_m, 0, pipe_z(o)), elements,
                                     beam::AnnularSection::from_diameters(pipe_d, pipe_d - 2 * pipe_t), material);
  // the ends move with their blocks (paper: "displacements along the strike direction are
  // constrained at the two extreme nodes"); stiffness-proportional damping 2e-4 s (the paper
  // forms a damping matrix but gives no values); no rolling moment at the pipe's surface
  typename Sim::Setup setup{model, material, beam::Newmark{0.5, 0.25, 0.0, 2e-4}, {PipeEnd::fixed, PipeEnd::fixed}, paper_law(o), {}};
  setup.beam_every = o.beam_every;
  // a bedded packing (bed_in) keeps the pipe as its bed bent it, with its contacts' springs; the pour's packing has none
  if (!o.packing.empty())
    if (auto start = coupling::load_pipe_start(coupling::pipe_start_path(o.packing), elements + 1, packing.particles.size())) {
      std::printf("the pipe starts bent as the bed left it (largest displacement %.3g m, %zu pipe contact springs), the grains with %zu contact springs\n",
                  start->displacements.cwiseAbs().maxCoeff(), start->contact_springs.size(), packing.springs.pairs.size() + packing.springs.walls.size());
      setup.start = std::move(*start);
    }
  sim.set_pipe(setup);
  sim.prepare();
  examples::Checkpoints checkpoints(sim, o.checkpoints, o.out + "/checkpoint.bin");
  const auto n = sim.soil.particles.size();
  std::printf("%zu grains, dt %.3g s (%.2f of the limit; the rolling spring sets it), pipe every %d steps\n", n, sim.soil.dt_s(),
              sim.soil.dt_s() / sim.soil.setup_time_step_limit_s(), sim.beam_every());

  io::CsvTable series(o.out + "/strike_slip.csv", {"time_s", "slip_m", "max_tensile_strain", "max_compressive_strain", "max_node_force_n",
                                                   "pipe_contacts"});
  // the energy account (--energy): every column summed from its own forces' work (docs/coupling.md)
  std::optional<io::CsvTable> energy;
  if constexpr (SoilT::tracks_energy)
    energy.emplace(o.out + "/energy.csv",
                   std::vector<std::string>{"time_s", "slip_m", "work_in_j", "walls_work_j", "pipe_support_work_j", "pipe_weight_work_j",
                                            "soil_kinetic_j", "soil_elastic_j", "soil_potential_j", "pipe_kinetic_j",
                                            "pipe_internal_work_j", "pipe_contacts_stored_j", "dashpots_j", "friction_j", "rolling_j",
                                            "pipe_damping_j", "pipe_contacts_dissipated_j", "balance_error_j", "initial_j",
                                            "coupling_error_j"});
  auto add_energy = [&](const Sim& s) {
    if constexpr (SoilT::tracks_energy) {
      const auto e = s.energy();
      energy->add({s.time_s(), s.ground_amount_m(), e.work_in_j(), e.soil.wall_work_j, e.pipe.support_work_j, e.pipe_weight_work_j,
                   e.soil.kinetic_j, e.soil.elastic_j, e.soil.potential_j, e.pipe.kinetic_j, e.pipe.internal_work_j,
                   e.pipe_contacts_stored_j, e.soil.dashpot_j, e.soil.friction_j, e.soil.rolling_j, e.pipe.damping_j,
                   e.pipe_contacts_dissipated_j(), e.balance_error_j(), e.initial_j(), e.coupling_error_j()});
    } else {
      (void)s;
    }
  };
  examples::Frames frames(o.out, "strike_slip", "pipe", 0.05, sim.time_s());
  // force-displacement of the nodes beside the fault (paper 001 fig. 8)
  coupling::NodeHistory nodes(o.out + "/node_force_displacement.csv", {elements / 2 - 2, elements / 2 - 1, elements / 2 + 1, elements / 2 + 2});
  StrainPeaks peak, at_end, middle;  // over the run; at the full slip; at the full slip within L/4 of the fault
  std::vector<std::array<double, 2>> force_curve;  // slip, largest node force
  int profile = 1;  // the next quarter of the slip whose particle loads are written
  if (energy) checkpoints.track(series, frames, nodes, peak, at_end, middle, force_curve, profile, *energy);
  else checkpoints.track(series, frames, nodes, peak, at_end, middle, force_curve, profile);
  auto observe = [&](const Sim& s) {
    const auto p = strain_peaks(s.pipe(), x_f, o.length_m);
    at_end = p;
    middle = strain_peaks(s.pipe(), x_f, 0.25 * o.length_m);
    if (p.tension > peak.tension) peak.tension = p.tension, peak.tension_x = p.tension_x;
    if (p.compression < peak.compression) peak.compression = p.compression, peak.compression_x = p.compression_x;
    const double f = max_node_force(s), slip = s.ground_amount_m();
    series.add({s.time_s(), slip, p.tension, p.compression, f, static_cast<double>(s.pipe_contacts().touching())});
    add_energy(s);
    nodes.add(s);
    if (slip > 0) force_curve.push_back({slip, f});
    // the particle force per node at a quarter, half, three quarters and all of the slip (fig. 5)
    // (within half a step's slip: the run ends within half a step of the slip's end, on either side)
    if (profile <= 4 && slip >= 0.25 * profile * o.slip_m - slip_rate * s.soil.dt_s()) {
      coupling::write_pipe_loads(o.out + "/pipe_loads_" + std::to_string(25 * profile) + ".csv", s);
      ++profile;
    }
    if (frames.observe(s)) {
      series.write();
      nodes.write();
      if (energy) energy->write();
    }
    checkpoints.observe(s);  // last: the checkpoint holds this observation's rows and frame
  };
  const auto every = std::max<std::size_t>(1, static_cast<std::size_t>(0.002 / sim.soil.dt_s()));
  examples::bed_in(sim, settle_s, observe, every, o.out + "/bedded_packing.txt", packing.lo_m, packing.hi_m);
  sim.run_until(sim.ground().duration_s() + 1e-9, observe, every, true);
  if (checkpoints.save_if_stopped(sim)) {
    series.write();
    nodes.write();
    if (energy) energy->write();
    RunResult stopped;
    stopped.exit_code = checkpoints.exit_code();
    return stopped;
  }
  checkpoints.close();  // the end's observation: not replayed by a resumed run
  observe(sim);
  series.write();
  nodes.write();
  frames.last(sim);
  if constexpr (SoilT::tracks_energy) {
    energy->write();
    const auto e = sim.energy();
    std::printf("\nenergy: work in %.4g J (walls %.4g, pipe supports %.4g, pipe weight %.4g); dissipated %.4g J (dashpots %.4g, "
                "friction %.4g, rolling %.4g, pipe damping %.4g, pipe contacts %.4g); balance error %.3g J (%.2f %% of the larger; "
                "of it the coupling's %.3g J)\n",
                e.work_in_j(), e.soil.wall_work_j, e.pipe.support_work_j, e.pipe_weight_work_j, e.dissipated_j(), e.soil.dashpot_j,
                e.soil.friction_j, e.soil.rolling_j, e.pipe.damping_j, e.pipe_contacts_dissipated_j(), e.balance_error_j(),
                100.0 * e.balance_error_j() / std::max(e.work_in_j(), e.dissipated_j()), e.coupling_error_j());
    const std::string energy_plot =
        "set terminal pngcairo size 900,600\nset output 'energy.png'\nset datafile separator ','\nset grid\nset key left top\n"
        "set title 'energy account (paper 001 scene; the slip starts at 0.05 s)'\nset xlabel 'time [s]'\nset ylabel 'J'\n"
        "plot 'energy.csv' using 1:3 with lines lw 2 title 'work in', '' using 1:($13+$14+$15+$16+$17) with lines lw 2 "
        "title 'dissipated', '' using 1:($7+$8+$9+$10+$11+$12-$19) with lines lw 2 title 'stored - initial (kinetic, elastic, potential, pipe)', "
        "'' using 1:18 with lines title 'balance error'\n";
    if (!io::run_gnuplot(o.out + "/energy.plt", energy_plot)) std::printf("(no PNG: gnuplot is missing or failed on energy.plt, left for later)\n");
  }
  beam::write_pipe_profile(o.out + "/profile.csv", sim.pipe());

  // the largest force against slip: least-squares line and its coefficient of determination,
  // past the first quarter of the slip (the start, where the end walls set off at full speed
  // against soil at rest, kinks the end elements: measured)
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, f_half = 0, m = 0;
  for (const auto& [x, y] : force_curve) {
    if (x <= 0.5 * o.slip_m) f_half = y;
    if (x < 0.25 * o.slip_m) continue;
    sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y, m += 1;
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx), intercept = (sy - slope * sx) / m;
  const double r2 = std::pow(m * sxy - sx * sy, 2) / ((m * sxx - sx * sx) * (m * syy - sy * sy));
  const double ratio = at_end.tension / -at_end.compression;
  auto rel = [](double a, double b) { return 100.0 * (a - b) / b; };
  std::printf("\n%-50s %12s %10s %8s\n", "", "pipedem", "paper", "diff %");
  std::printf("%-50s %12.3e (x %.2f m)\n", "peak tensile strain at the full slip", at_end.tension, at_end.tension_x);
  std::printf("%-50s %12.3e (x %.2f m)\n", "peak compressive strain at the full slip", at_end.compression, at_end.compression_x);
  std::printf("%-50s %12.3f %10.2f %8.1f\n", "tension over compression (the key number)", ratio, 1.22, rel(ratio, 1.22));
  std::printf("%-50s %12.3f %10.2f %8.1f\n", "  the same within L/4 of the fault", middle.tension / -middle.compression, 1.22,
              rel(middle.tension / -middle.compression, 1.22));
  std::printf("%-50s %12.3f %10.2f %8.1f\n", "  the same, peaks over the whole run", peak.tension / -peak.compression, 1.22,
              rel(peak.tension / -peak.compression, 1.22));
  std::printf("%-50s %12.3e / %.3e (x %.2f / %.2f m)\n", "  peaks over the run, tension / compression", peak.tension, peak.compression,
              peak.tension_x, peak.compression_x);
  std::printf("%-50s %12.2f %10s\n", "largest node force against slip, N/m", slope, "");
  std::printf("%-50s %12.3f %10s\n", "  intercept, N", intercept, "");
  std::printf("%-50s %12.3f %10s\n", "  R^2 of the line past 1/4 of the slip", r2, "linear");
  std::printf("(band at the reference resolution: tension over compression in [1.0, 1.5])\n");
  std::printf("%zu grains, %zu steps, %zu pair-list rebuilds\n", n, sim.soil.step_count(), sim.soil.rebuild_count());
  // the title names the scene that ran (the default, --full or any other size), not a fixed label
  std::ostringstream title;
  title << "paper 001 (strike-slip): " << o.length_m * 100 << " x " << o.width_m * 100 << " cm box, " << o.height_m * 100
        << " cm of " << o.grain_d_m * 1000 << " mm grains, " << n << " grains";
  const std::string plot =
      "set terminal pngcairo size 1300,900\nset output 'strike_slip.png'\nset datafile separator ','\nset multiplot layout 2,2 title '" +
      title.str() + "'\nset grid\n"
      "set title 'fig. 5: particle force per node'\nset xlabel 'x [m]'\nset ylabel 'F_y [N]'\n"
      "plot for [p in '25 50 75 100'] 'pipe_loads_'.p.'.csv' using 3:5 with linespoints title p.' % of the slip'\n"
      "set title 'fig. 7: peak strains'\nset xlabel 'slip [mm]'\nset ylabel 'strain'\n"
      "plot 'strike_slip.csv' using ($2*1000):3 with lines lw 2 title 'tension', '' using ($2*1000):(-$4) with lines lw 2 title '-compression'\n"
      "set title 'fig. 8: force-displacement beside the fault'\nset xlabel 'u_y [mm]'\nset ylabel 'F_y [N]'\n"
      "plot for [k in '" + std::to_string(elements / 2 - 2) + " " + std::to_string(elements / 2 - 1) + " " + std::to_string(elements / 2 + 1) +
      " " + std::to_string(elements / 2 + 2) +
      "'] 'node_force_displacement.csv' using ($3==k+0 ? $5*1000 : 1/0):8 with points pt 7 ps 0.3 title 'node '.k\n"
      "set title 'fig. 9: largest node force against slip'\nset xlabel 'slip [mm]'\nset ylabel 'F [N]'\n"
      "plot 'strike_slip.csv' using ($2*1000):5 with lines lw 2 title 'pipedem', " + std::to_string(intercept) + " + " +
      std::to_string(slope / 1000) + " * x with lines dt 2 title 'line'\nunset multiplot\n";
  if (!io::run_gnuplot(o.out + "/strike_slip.plt", plot)) std::printf("(no PNG: gnuplot is missing or failed on strike_slip.plt, left for later)\n");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("wall time %.0f s\n", wall_s);
  // one line for scripts (bench/coupled_accuracy.sh)
  std::printf("key: ratio=%.6g tension=%.6g compression=%.6g force_slope=%.6g dt_s=%.6g beam_every=%d wall_s=%.3f\n", ratio,
              at_end.tension, at_end.compression, slope, sim.soil.dt_s(), sim.beam_every(), wall_s);
  const double f_end = force_curve.empty() ? 0 : force_curve.back()[1];
  RunResult result{0, ratio, at_end.tension, at_end.compression, slope, f_end, f_half};
  if constexpr (SoilT::tracks_energy) {
    const auto e = sim.energy();
    result.energy_error = std::abs(e.balance_error_j()) / std::max(e.work_in_j(), e.dissipated_j());
  }
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    pipedem::io::install_stop_handlers();  // SIGINT, SIGTERM: a checkpoint in the coupled run, a clean exit before it
    examples::Arguments args(argc, argv);
    while (args.next()) {
      const std::string& key = args.key();
      if (key == "--length") o.length_m = args.number();
      else if (key == "--width") o.width_m = args.number();
      else if (key == "--height") o.height_m = args.number();
      else if (key == "--grain-d") o.grain_d_m = args.number();
      else if (key == "--slip") o.slip_m = args.number();
      else if (key == "--pipe-modulus") o.pipe_modulus_pa = args.number();
      else if (key == "--rolling-alpha") o.rolling_alpha = args.number();
      else if (key == "--packing") o.packing = args.value();
      else if (key == "--seed") o.packing_seed = args.seed();
      else if (key == "--dt-fraction") o.dt_fraction = args.number();
      else if (key == "--beam-every") o.beam_every = args.beam_every();
      else if (key == "--settle-max") o.settle_max_s = args.number();
      else if (o.checkpoints.read(args)) continue;
      else if (key == "--out") o.out = args.value();
      else if (key == "--threads") args.threads();
      else if (key == "--check") o.check = true;
      else if (key == "--check-error") o.check_error = true;
      else if (key == "--energy") o.energy = true;
      else if (key == "--dry-run") o.dry_run = true;
      else if (key == "--small-displacement") o.small_displacement = true;
      else if (key == "--scale-springs") o.scale_springs = true;
      else if (key == "--full") o.height_m = 0.295, o.grain_d_m = 0.01;
      else
        throw input_error("option", key, "--length, --width, --height, --grain-d, --slip, --pipe-modulus, --rolling-alpha, --packing, --seed, "
                                         "--dt-fraction, --beam-every, --settle-max, --checkpoint-every, --resume, --out, --threads, --check, --check-error, --energy, --small-displacement, "
                                         "--scale-springs, --full, --dry-run");
    }
    check::positive("--slip", o.slip_m);
    check::non_negative("--settle-max", o.settle_max_s);
    check::positive("--pipe-modulus", o.pipe_modulus_pa);
    check::non_negative("--rolling-alpha", o.rolling_alpha);
    check::in_range("--dt-fraction", o.dt_fraction, 1e-3, 0.9, "[0.001, 0.9] of the stable limit");
    check::in_range("--grain-d", o.grain_d_m, 0.002, 0.05, "[0.002, 0.05] m");
    if (!(o.height_m > pipe_d + 4 * o.grain_d_m)) throw input_error("--height", o.height_m, "> D + 4 grain diameters (the pipe buried)");
    if (!(o.width_m > pipe_d + 2 * o.slip_m + 4 * o.grain_d_m)) throw input_error("--width", o.width_m, "> D + 2 slip + 4 grain diameters");
    std::filesystem::create_directories(o.out);
    const Law law = paper_law(o);
    std::printf("strike_slip (paper 001): box %.2f x %.2f m (periodic along y), ground %.3f m of %.1f mm grains of %.0f kg/m^3, kn %.4g N/m, "
                "kt %.4g N/m, cn %.4g, ct %.4g N s/m (%s), mu %.2g, k_r %.4g N m/rad, alpha %.2f; pipe D %.3f m t %.3f m E %.3g Pa, %d %s elements "
                "at z = %.3f m; slip %.0f mm, each half at %.0f mm/s\n",
                o.length_m, o.width_m, o.height_m, 1e3 * o.grain_d_m, grain_density, law.normal_stiffness_npm, law.tangential_stiffness_npm,
                law.normal_damping_nspm, law.tangential_damping_nspm, o.scale_springs ? "scaled from 1 cm grains" : "as printed", law.friction_coefficient,
                paper_rolling(o).rolling_stiffness_nm_per_rad, o.rolling_alpha, pipe_d, pipe_t, o.pipe_modulus_pa,
                elements, o.small_displacement ? "small-displacement" : "corotational", pipe_z(o), 1e3 * o.slip_m, 1e3 * slip_rate);
    if (o.dry_run) return 0;
    o.checkpoints.check_packing(o.packing);
    const dem::Packing packing = o.packing.empty() ? build_packing(o) : dem::load_packing(o.packing);

    auto run = [&](const Options& opt, std::chrono::steady_clock::time_point start) {
      if (opt.small_displacement) return opt.energy ? run_scene<TrackedSoil, SmallPipe>(opt, packing, start) : run_scene<Soil, SmallPipe>(opt, packing, start);
      return opt.energy ? run_scene<TrackedSoil, Pipe>(opt, packing, start) : run_scene<Soil, Pipe>(opt, packing, start);
    };
    const auto result = run(o, t0);
    if (result.exit_code != 0) return result.exit_code;
    if (o.check_error) {
      // the finest settings of bench/coupled_accuracy.sh: half the step, the pipe every step
      Options fine = o;
      fine.dt_fraction = 0.5 * o.dt_fraction;
      fine.beam_every = 1;
      fine.checkpoints = {};
      fine.energy = false;
      fine.out = o.out + "/check_error";
      std::filesystem::create_directories(fine.out);
      std::printf("\n--check-error: the same scene and packing at %.3g of the stable limit with the pipe every step (into %s)\n",
                  fine.dt_fraction, fine.out.c_str());
      const auto ref = run(fine, std::chrono::steady_clock::now());
      if (ref.exit_code != 0) return ref.exit_code;
      char what[96];
      std::snprintf(what, sizeof what, "%.3g of the stable limit, the pipe every step", fine.dt_fraction);
      examples::print_error_estimate({{"tension over compression", result.ratio, ref.ratio},
                                      {"peak tensile strain at the full slip", result.tension, ref.tension},
                                      {"peak compressive strain at the full slip", result.compression, ref.compression},
                                      {"largest node force against slip [N/m]", result.force_slope, ref.force_slope}},
                                     what);
    }
    if (o.check) {
      // tension at least 10 % above compression; the force grows
      if (!(result.ratio > 1.1 && result.force_at_end > 1.1 * result.force_at_half)) {
        std::fprintf(stderr, "check failed: tension over compression %.3f (needs > 1.1), largest force %.3g N at the slip against %.3g N at half\n",
                     result.ratio, result.force_at_end, result.force_at_half);
        return 2;
      }
      // the energy account closes: its error is the DEM's own (docs/dem.md), 0.94 % at the ctest's size at 0.4 or 0.2 of the limit
      if (result.energy_error > 0.02) {
        std::fprintf(stderr, "check failed: the energy balance is off by %.2f %% of the larger of work in and dissipated (needs < 2 %%)\n",
                     100.0 * result.energy_error);
        return 2;
      }
    }
    return 0;
  } catch (const examples::Stopped& s) {
    return examples::stopped_exit(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
