// Paper 004's scene, scaled: a steel pipe (D 0.457 m) pulled along its axis at 50 mm/s through dense
// sand (Cundall-Strack with Yade's rolling resistance, table 3), the soil built by radius expansion
// to porosity 0.41 around the pipe and settled under gravity (or deposited under gravity), the pipe
// then let down with its bedding (--held-pipe keeps it still). A slice of the chamber's cross-section
// (2.5 m wide, 0.7 m of bedding, 1.15 m of cover), periodic along the pipe, stands for the pipe's
// length: the pipe runs through both periodic faces, so no grain meets its ends; the slice's floor
// and side walls hold the soil back during the pull (--wall-friction), as the chamber's front wall did.
//
//   axial_pullout [--length 0.3] [--width 2.5] [--bedding 0.7] [--cover 1.15] [--pull 0.06]
//                 [--d-min 0.03] [--d-max 0.05] [--interface-friction 30] [--wall-friction 35]
//                 [--porosity 0.41] [--rolling-moment 1] [--fine-zone 0] [--fine-scale 0.643]
//                 [--preparation expansion|deposition]
//                 [--packing FILE] [--seed 4] [--dt-fraction 0.2] [--beam-every N] [--out out/axial_pullout]
//                 [--threads N] [--check] [--check-error] [--held-pipe] [--pipe-rolling-moment 0] [--full] [--checkpoint-every S] [--resume CHECKPOINT]
//                 [--dry-run]
//
// --checkpoint-every writes <out>/checkpoint.bin every S seconds of simulated time; SIGINT or
// SIGTERM stops the run at the end of a step with that checkpoint and the outputs so far (exit
// 128 + the signal); --resume continues from it with the same options and --packing (the
// checkpoint holds the observer's series, peaks and frame list too: the outputs are those of a run
// never stopped, in this --out or another).
// A stop signal while the packing is built (the growth, the shrinking, either settling) writes
// <out>/pour_checkpoint.bin (also every S seconds of its simulated time with --checkpoint-every);
// --resume with it goes on with the build where it stopped, then the pull.
//
// --check-error pulls again on the same packing at half the step with the pipe stepped every DEM
// step and prints the key numbers' relative differences (this run's error estimate for its
// resolution).
//
// --full: a 1 m periodic slice of the same cross-section, grains 2.3-3.6 cm (28-44 mm after the
// expansion: Fraser River sand's 0.26 mm scaled by 140, paper 004) with paper 004's zone 1, a ring
// D / 2 thick about the pipe of grains 90 / 140 the size, pulled to 200 mm (options after --full
// override it). Key numbers: peak F'_A = F_A / (gamma H pi D L) and the displacement
// at the peak, post-peak F'_A, the ASCE (1984) value, the back-calculated K, and the radial pressure
// on the pipe before and at the peak. --check exits non-zero unless the peak F'_A exceeds the ASCE
// value by at least 10 % (the paper's finding: K0 underestimates the normal stress in dense sand).
// --dry-run prints the parameters, once checked, and stops before the pour.
#include <cstdio>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "../common/checkpoints.hpp"
#include "../common/cli.hpp"
#include "../common/frames.hpp"


namespace {
using namespace pipedem;
using Law = contact::CundallStrack;
using Rolling = contact::YadeRolling;
using Soil = dem::Soil<Law, Rolling, integrate::LocalDamping<>, search::VerletCells, none, walls::Periodic<0>>;
using Pipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::SmallDisplacement, beam::Newmark>;
using Sim = Simulator<Soil, Pipe, ground::AxialMovement>;

// paper 004, table 3; the pipe 457 mm x 12.7 mm (the text's 46 mm is a typo, REFERENCES.md)
constexpr double grain_density = 2720.0, grain_e = 150e6, stiffness_ratio = 0.7, phi_micro = 35.0, beta_r = 0.15, eta_r = 1.0,
                 damping = 0.2;
constexpr double pipe_d = 0.457, pipe_t = 0.0127, pull_speed = 0.05;
// ASCE (1984), paper 004 eq. 1 and sec. "Comparison": K0 = 1 - sin 44 deg, delta = 36 deg
constexpr double asce_phi = 44.0, asce_delta = 36.0;

struct Options {
  double length_m = 0.3, width_m = 2.5, bedding_m = 0.7, cover_m = 1.15, pull_m = 0.06;
  double d_min_m = 0.03, d_max_m = 0.05, interface_friction_deg = 30.0, porosity = 0.41, wall_friction_deg = phi_micro;
  double dt_fraction = 0.2;  ///< the step as a fraction of the estimated stable limit
  double rolling_moment = eta_r;  ///< eta_r, the rolling moment's cap over |F_N| (r_A + r_B) / 2 (paper 004 table 3: 1)
  /// Paper 004's zone 1: a ring of finer grains about the pipe, `fine_zone_m` thick from its surface
  /// [m] (0: none; the paper gives no thickness), their diameters `fine_scale` times the rest's (the
  /// paper's scale factors 90 next to the pipe and 140 elsewhere: 90 / 140)
  double fine_zone_m = 0.0, fine_scale = 90.0 / 140.0;
  int beam_every = 0;        ///< DEM steps per pipe step; 0: automatic
  unsigned packing_seed = 4; ///< the random cloud's seed (an ensemble of packings: bench/pullout_accuracy.sh)
  std::string packing, out = "out/axial_pullout", preparation = "expansion";
  bool check = false, check_error = false, dry_run = false;
  bool held_pipe = false;  ///< the pipe held still while the soil settles (not let down with its bedding)
  /// eta_r of the pipe's contacts (with the grains' beta_r, the lever the grain's radius); 0: the
  /// grains roll freely on the pipe. Paper 004 does not say what its facets did.
  double pipe_rolling_moment = 0.0;
  examples::CheckpointOptions checkpoints;
};

/// wall_friction_deg: 0 while the packing is built (smooth chamber walls, paper 004); during the pull
/// the floor and side walls of the slice hold the soil back, as the chamber's front wall did
Soil make_soil(const Options& o, double wall_friction_deg) {
  Soil soil;
  soil.law = {grain_e, stiffness_ratio, phi_micro};
  Law wall = soil.law;
  wall.friction_angle_deg = wall_friction_deg;
  soil.wall_law = wall;
  soil.rolling = {.stiffness_coefficient = beta_r, .moment_coefficient = o.rolling_moment};
  soil.integrator.coefficient = damping;
  soil.periodic = {0.0, o.length_m};
  soil.warn = [](const std::string& s) { std::printf("note: %s\n", s.c_str()); };
  return soil;
}

Vec3 box_lo(const Options& o) { return {0.0, -0.5 * o.width_m, 0.0}; }
Vec3 box_hi(const Options& o) { return {o.length_m, 0.5 * o.width_m, o.bedding_m + o.cover_m}; }

const auto pipe_section = beam::AnnularSection::from_diameters(pipe_d, pipe_d - 2 * pipe_t);
/// How far the pipe reaches beyond each periodic face [m]: no grain meets its ends while the pull is
/// at most this (the paper's whole 200 mm).
constexpr double pipe_overhang_m = 0.2;
const beam::LinearElastic steel{2.0e11, 0.3, 7850.0};

/// The pipe runs 0.2 m past both periodic faces, held at its ends; its surface law is the grains'
/// with the facets' friction (paper 004: 30 deg matched the test) and K_N = 2 E r_grain (a wall).
/// With `sinks`, its ends are free to move vertically (held in x and y, kept level): the pipe
/// settles with its bedding under its own weight and the soil's.
template <class S>
void add_pipe(S& sim, const Options& o, double friction_deg, bool sinks = false) {
  auto model = beam::Model::straight(Vec3(-pipe_overhang_m, 0, o.bedding_m), Vec3(o.length_m + pipe_overhang_m, 0, o.bedding_m), 4,
                                     pipe_section, steel);
  PipeEnds ends{PipeEnd::fixed, PipeEnd::fixed};
  if (sinks) {
    ends = {PipeEnd::free, PipeEnd::free};
    for (const index_t node : {index_t{0}, static_cast<index_t>(model.nodes() - 1)})
      for (const int dof : {0, 1, 3, 4, 5}) model.prescribed.push_back({node, dof, 0.0});
  }
  const Law surface{grain_e, stiffness_ratio, friction_deg};
  // stiffness-proportional Rayleigh damping (beta 2e-4 s, as examples/fault_types): without it the
  // staggered coupling pumps energy into the undamped pipe and the soil around it never comes to
  // rest (measured: unbalanced force growing from 2 to 46 times the weight in 0.25 s); a rigid pull
  // is not damped by it
  const Rolling rolling =
      o.pipe_rolling_moment > 0.0 ? Rolling{.stiffness_coefficient = beta_r, .moment_coefficient = o.pipe_rolling_moment} : Rolling{};
  sim.set_pipe({model, steel, beam::Newmark{0.5, 0.25, 0.0, 2e-4}, ends, surface, rolling, o.beam_every, sinks});
}

/// Where the pour around the pipe held still stands, for its checkpoints.
struct HeldPour {
  enum Phase : int { growing, shrinking, settling };
  int phase = growing;
  dem::ExpansionProgress growth;
  int shrinks = 0;
  double stored_pa = 0.0;  ///< the pressure on the pipe that the growth left [Pa]
  dem::SettleReport settle;
};
/// The same while the pipe is let down with the soil (its own simulator).
struct LetDown {
  dem::SettleReport first, sinking;  ///< the settling with the pipe held, and this one
};

/// The packing around the pipe held still, saved to out/packing.txt. "expansion" (paper 004): a
/// sparse cloud with the pipe's volume kept empty, radii grown without friction to the porosity in
/// the closed box, shrunk until the stress the growth stored is gone, the lid lifted away, friction
/// on, settling under gravity. "deposition": a cloud
/// poured under gravity around the pipe, the grains above the surface removed. Both settle with
/// local damping 0.7 (the state matters, not the history); the pull runs with the paper's 0.2.
dem::Packing build_packing(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Soil soil = make_soil(o, 0.0);
  soil.integrator.coefficient = 0.7;
  const Vec3 lo = box_lo(o), hi = box_hi(o);
  const bool expansion = o.preparation == "expansion";
  const double cloud_fraction = expansion ? 0.3 : 0.32, settled_fraction = 0.58;
  const Vec3 cloud_hi(hi.x(), hi.y(), expansion ? hi.z() : lo.z() + (hi.z() - lo.z()) * settled_fraction / cloud_fraction);
  const dem::CylinderKeepOut pipe{Vec3(0, 0, o.bedding_m), Vec3(1, 0, o.bedding_m), 0.5 * pipe_d};
  dem::CloudSettings cloud{.lo_m = lo, .hi_m = cloud_hi, .solid_fraction = cloud_fraction, .density_kgm3 = grain_density, .seed = o.packing_seed};
  // paper 004's zone 1 first (a cloud of the finer grains in the ring about the pipe, as dense as
  // the rest's), then the rest around it; the radius expansion grows both by one factor
  const double zone_r = 0.5 * pipe_d + o.fine_zone_m;
  const auto sizes = dem::SizeDistribution::uniform_diameter(o.d_min_m, o.d_max_m);
  std::size_t fine_placed = 0;
  if (o.fine_zone_m > 0.0) {
    const auto fine_sizes = dem::SizeDistribution::uniform_diameter(o.fine_scale * o.d_min_m, o.fine_scale * o.d_max_m);
    dem::CloudSettings ring = cloud;
    ring.lo_m = Vec3(lo.x(), -zone_r, o.bedding_m - zone_r);
    ring.hi_m = Vec3(hi.x(), zone_r, o.bedding_m + zone_r);
    const double ring_volume = pi * (zone_r * zone_r - 0.25 * pipe_d * pipe_d) * o.length_m;
    ring.count = static_cast<std::size_t>(std::llround(cloud_fraction * ring_volume / (pi / 6.0 * fine_sizes.mean_cube_m3())));
    const dem::CylinderKeepOut zone{pipe.a_m, pipe.b_m, zone_r};
    const auto outside_ring = [&](const Vec3& x, double r) { return pipe(x, r) || !zone(x, -r); };
    fine_placed = dem::random_cloud(soil.particles, fine_sizes, ring, outside_ring).placed;
    // the rest as dense as the ring: the count of the box less the zone's cylinder
    cloud.count = static_cast<std::size_t>(
        std::llround(cloud_fraction * ((cloud_hi - lo).prod() - pi * zone_r * zone_r * o.length_m) / (pi / 6.0 * sizes.mean_cube_m3())));
  }
  const auto c = dem::random_cloud(soil.particles, sizes, cloud, dem::CylinderKeepOut{pipe.a_m, pipe.b_m, zone_r});
  std::printf("packing (%s): %zu grains of %.0f-%.0f mm", o.preparation.c_str(), c.placed, 1e3 * o.d_min_m, 1e3 * o.d_max_m);
  if (fine_placed > 0)
    std::printf(" and %zu of %.0f-%.0f mm within %.3f m of the pipe", fine_placed, 1e3 * o.fine_scale * o.d_min_m, 1e3 * o.fine_scale * o.d_max_m,
                o.fine_zone_m);
  std::printf(" in a cloud of %.2f x %.2f x %.2f m around the pipe\n", o.length_m, o.width_m, cloud_hi.z());
  std::fflush(stdout);
  if (expansion) soil.walls = walls::box(lo, hi, 1u << walls::z_high);  // the lid closes the box while the radii grow
  Simulator<Soil, Pipe, ground::Still> sim(soil);
  sim.set_ground({}, lo, cloud_hi, 0b011100);  // y faces and floor; periodic along x
  add_pipe(sim, o, phi_micro);
  sim.prepare();
  // checkpoints of the pour (examples::PourCheckpoints): the growth, the shrinking and the first
  // settling in `sim`, the pipe's letting down in `sinking` (a checkpoint of its own kind)
  const std::string path = examples::pour_checkpoint_path(o.out), sinking_kind = std::string(examples::pour_checkpoint_kind) + " (the pipe let down)";
  const bool resume_sinking = o.checkpoints.resumes_pour() && pipedem::io::checkpoint_kind(o.checkpoints.resume) == sinking_kind;
  examples::PourCheckpoints<decltype(sim), HeldPour> held(sim, o.checkpoints, path);
  HeldPour at = held.from();
  const double pipe_volume = pi / 4 * pipe_d * pipe_d * o.length_m;
  if (expansion && !resume_sinking) {
    // the porosity is of the soil's volume, the box less the pipe's
    const double box = (hi - lo).prod(), target_box = 1.0 - (1.0 - o.porosity) * (box - pipe_volume) / box;
    if (at.phase < HeldPour::settling) {
      sim.soil.law.friction_angle_deg = 0.0;
      sim.soil.law.prepare();
    }
    if (at.phase == HeldPour::growing) {
      bool stopped = false;
      const double n_grown = dem::expand_radii(
          sim.soil, lo, hi, {.target_porosity = target_box, .stages = 100, .steps_per_stage = 60, .final_relaxations = 30}, [&] { sim.step(); },
          [&](const dem::ExpansionProgress& p) {
            at.growth = p;
            stopped = p.stopped;
            held.observe(at);
          },
          at.growth);
      held.save_if_stopped(at, stopped, "while the packing was built (radius expansion)");
      std::printf("  radius expansion: box porosity %.3f (target %.3f), coordination %.2f, %.0f s\n", n_grown, target_box,
                  dem::coordination_number(sim.soil), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::fflush(stdout);
      at.phase = HeldPour::shrinking;
    }
    // the growth jams the frictionless grains before the porosity is reached, storing hundreds of
    // kPa (measured on the pipe: 320 kPa at 0.42); lifting the lid on that throws the top layers
    // out of the box. So the radii are shrunk in small steps, the lid still on, until the mean
    // pressure on the pipe is below half the geostatic stress at the springline, then the lid lifted
    auto pipe_pressure = [&] {
      double f = 0;
      for (const auto& c : sim.pipe_contacts().contacts())
        if (c.touching) f += c.normal_force_n;
      return f / (pi * pipe_d * o.length_m);
    };
    if (at.phase == HeldPour::shrinking) {
      const double geostatic = grain_density * (1.0 - o.porosity) * 9.81 * (hi.z() - o.bedding_m);
      if (at.shrinks == 0) at.stored_pa = pipe_pressure();
      while (pipe_pressure() > 0.5 * geostatic && at.shrinks < 100) {
        sim.soil.particles.scale_radii(0.999);
        sim.soil.time_step.time_step_s = 0.0;  // estimated again for the lighter grains
        sim.soil.particles_changed();
        for (int round = 0; round < 3; ++round) {
          sim.soil.particles.velocity_mps.setZero();
          sim.soil.particles.spin_radps.setZero();
          for (int k = 0; k < 50; ++k) sim.step();
        }
        ++at.shrinks;
        held.observe(at);
        held.save_if_stopped(at, pipedem::io::stop_signal() != 0, "while the packing was built (shrinking the radii)");
      }
      std::printf("  pressure on the pipe %.0f kPa after the growth, %.1f kPa after %d shrinks of 0.1 %% (box porosity %.3f)\n", 1e-3 * at.stored_pa,
                  1e-3 * pipe_pressure(), at.shrinks, dem::porosity(sim.soil.particles, lo, hi));
      std::fflush(stdout);
      sim.soil.walls[0].point_m.z() += 100.0;
      at.phase = HeldPour::settling;
    }
    sim.soil.law.friction_angle_deg = phi_micro;
    sim.soil.law.prepare();
  }
  auto progress = examples::settle_progress(0.05);
  // the unbalanced force is over the weight: deep in a packing the contact forces are tens of weights
  dem::SettleReport r = at.settle;
  if (!resume_sinking) {
    at.phase = HeldPour::settling;
    r = dem::settle(sim.soil, {.max_time_s = expansion ? 1.0 : 2.5, .kinetic_energy_ratio = 1e-5, .unbalanced_force_ratio = 0.2, .min_time_s = 0.2},
                    [&] { sim.step(); },
                    [&](const dem::SettleReport& now) {
                      progress(now);
                      at.settle = now;
                      held.observe(at);
                    },
                    at.settle);
    at.settle = r;
    held.save_if_stopped(at, r.stopped, "while the packing was built");
  }
  auto& p0 = sim.soil.particles;
  if (!expansion) p0.erase_if([&](index_t i) { return p0.position_m(2, i) > hi.z(); });
  // Paper 004: "the pipe and the surrounding particles were allowed to freely move under gravity".
  // Held still, the pipe loses its bedding as the soil below it settles (measured: no pressure
  // from 202.5 to 315 deg, the whole lower half, at rest and at the peak); so it is let down with
  // it, then held where it came to rest, and the scene is moved up by what it sank: the pipe's axis
  // is again at z = bedding, the floor at z = what it sank.
  // (resumed in this phase, `free` is set up on the cloud and the checkpoint read over it)
  Soil free = make_soil(o, 0.0);
  free.integrator.coefficient = 0.7;
  free.particles = p0;
  free.particles.velocity_mps.setZero();
  free.particles.spin_radps.setZero();
  Simulator<Soil, Pipe, ground::Still> sinking(free);
  sinking.set_ground({}, lo, hi, 0b011100);
  add_pipe(sinking, o, phi_micro, !o.held_pipe);
  sinking.prepare();
  std::printf("\n  the pipe let down with the soil\n");
  std::fflush(stdout);
  examples::PourCheckpoints<decltype(sinking), LetDown> letting(sinking, o.checkpoints, path, sinking_kind);
  LetDown down = letting.from();
  if (!letting.resumed()) down.first = r;
  r = down.first;
  const auto s = dem::settle(sinking.soil, {.max_time_s = 1.0, .kinetic_energy_ratio = 1e-5, .unbalanced_force_ratio = 0.2, .min_time_s = 0.2},
                             [&] { sinking.step(); },
                             [&](const dem::SettleReport& now) {
                               progress(now);
                               down.sinking = now;
                               letting.observe(down);
                             },
                             down.sinking);
  down.sinking = s;
  letting.save_if_stopped(down, s.stopped, "while the pipe settled into the packing");
  const Eigen::VectorXd& u = sinking.pipe().displacements();
  double sank = 0;
  for (Eigen::Index k = 0; k < u.size() / 6; ++k) sank -= u[6 * k + 2] / static_cast<double>(u.size() / 6);
  const double coordination = dem::coordination_number(sinking.soil);
  auto& p = sinking.soil.particles;
  p.position_m.row(2).array() += sank;
  const Vec3 shift(0, 0, sank), lo_moved = lo + shift, hi_moved = hi + shift;
  double v = 0;
  for (std::size_t i = 0; i < p.size(); ++i) v += 4.0 / 3.0 * pi * std::pow(p.radius_m[static_cast<Eigen::Index>(i)], 3);
  const double top = dem::surface_height_m(p, lo.x(), hi.x(), lo.y(), hi.y(), 0.95);
  std::printf("\n  settled in %.2f s%s, then %.2f s%s with the pipe %s (it sank %.1f mm): %zu grains of %.1f-%.1f mm, "
              "surface %.3f m above the floor, porosity %.3f of the soil below it (paper 004: 0.41), coordination %.2f "
              "(paper: 5.5 in its element tests), %.0f s\n",
              r.time_s, r.converged ? "" : " (not fully at rest)", s.time_s, s.converged ? "" : " (not fully at rest)",
              o.held_pipe ? "held (--held-pipe)" : "let down", 1e3 * sank, p.size(),
              2e3 * p.min_radius(), 2e3 * p.max_radius(), top - lo_moved.z(),
              1.0 - v / (o.length_m * o.width_m * (top - lo_moved.z()) - pipe_volume), coordination,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  dem::save_packing(o.out + "/packing.txt", p, lo_moved, hi_moved);
  letting.done();
  return dem::load_packing(o.out + "/packing.txt");  // as a run with --packing reads it: the same bits either way
}

/// Mean normal pressure on the pipe in 16 sectors around it [Pa]; sector 0 at the +y springline,
/// counter-clockwise seen from +x (4 = crown, 12 = invert).
template <class S>
std::array<double, 16> radial_pressure(const S& sim, const Options& o) {
  std::array<double, 16> p{};
  const double area = 2 * pi * 0.5 * pipe_d * o.length_m / 16;
  for (const auto& c : sim.pipe_contacts().contacts()) {
    if (!c.touching) continue;
    const Vec3 x = sim.soil.particles.position_m.col(c.particle);
    const double a = std::atan2(x.z() - o.bedding_m, x.y());
    const auto k = static_cast<std::size_t>(std::lround(std::fmod(a / (2 * pi) * 16 + 16, 16))) % 16;
    p[k] += c.normal_force_n / area;
  }
  return p;
}

/// What one pull gives: the peak of F'_A, where it was, the post-peak mean and the ASCE value.
struct RunResult {
  double peak = 0, peak_at_m = 0, post_peak = 0, asce = 0;
  int exit_code = 0;  ///< 128 + the signal's number when a signal stopped the run
};

/// The pull on a packing: set-up, the pull with its observers and outputs, the key numbers.
RunResult run_scene(const Options& o, const dem::Packing& packing, std::chrono::steady_clock::time_point t0) {
  Soil soil = make_soil(o, o.wall_friction_deg);
  soil.particles = packing.particles;
  soil.time_step.recommended_fraction = o.dt_fraction;  // the pull's step (the packing keeps its own)
  const double start_s = 0.05;  // settle with the pipe's friction on before the pull
  Sim sim(soil);
  sim.set_ground(ground::AxialMovement{ground::Ramp{pull_speed, o.pull_m, start_s}}, packing.lo_m, packing.hi_m, 0b011100);
  add_pipe(sim, o, o.interface_friction_deg);
  sim.prepare();
  // the surface and the bulk unit weight of the settled soil give H and gamma of F'_A
  const auto& p = sim.soil.particles;
  const double top = dem::surface_height_m(p, 0, o.length_m, -0.5 * o.width_m, 0.5 * o.width_m, 0.95);
  double mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) mass += p.mass_kg[static_cast<Eigen::Index>(i)];
  const double gamma = mass * 9.81 / (o.length_m * o.width_m * (top - packing.lo_m.z()) - pi / 4 * pipe_d * pipe_d * o.length_m);
  const double depth = top - o.bedding_m, norm = gamma * depth * pi * pipe_d * o.length_m;
  const double k0 = 1.0 - std::sin(asce_phi * pi / 180.0);
  const double asce = (1.0 + k0) / 2.0 * std::tan(asce_delta * pi / 180.0);  // eq. 1 over gamma H pi D L
  std::printf("soil: %zu grains, unit weight %.0f N/m^3 (paper: 16,000), H %.3f m to the springline (H/D %.2f), dt %.3g s, pipe every %d steps\n",
              p.size(), gamma, depth, depth / pipe_d, sim.soil.dt_s(), sim.beam_every());
  // after H and gamma, which are the soil's before the pull: a resumed run normalises as the first did
  examples::Checkpoints checkpoints(sim, o.checkpoints, o.out + "/checkpoint.bin");

  io::CsvTable series(o.out + "/pullout.csv", {"time_s", "pipe_displacement_m", "axial_force_n", "normalized_axial_force", "pipe_contacts", "soil_mean_axial_velocity_mps"});
  examples::Frames frames(o.out, "axial_pullout", "pipe", 0.1, sim.time_s());
  double peak = 0, peak_at = 0;
  std::vector<std::array<double, 2>> curve;  // pipe displacement, F'_A
  std::array<double, 16> at_rest{}, at_peak{};
  checkpoints.track(series, frames, peak, peak_at, curve, at_rest, at_peak);
  auto axial_force = [&](const Sim& s) {
    double f = 0;
    const auto& l = s.pipe_loads();
    for (Eigen::Index k = 0; k < l.size() / 6; ++k) f -= l[6 * k];  // the soil's resistance, against the pull
    return f;
  };
  auto observe = [&](const Sim& s) {
    const double f = axial_force(s), fa = f / norm, u = s.ground_amount_m();
    // the soil's mean axial velocity: near the pull speed, the slice rides with the pipe
    const double v_soil = s.soil.particles.velocity_mps.row(0).mean();
    series.add({s.time_s(), u, f, fa, static_cast<double>(s.pipe_contacts().touching()), v_soil});
    curve.push_back({u, fa});
    if (s.time_s() < start_s) at_rest = radial_pressure(s, o);
    if (u > 0 && fa > peak) {
      peak = fa, peak_at = u;
      at_peak = radial_pressure(s, o);
    }
    if (frames.observe(s)) series.write();
    checkpoints.observe(s);
  };
  const auto every = std::max<std::size_t>(1, static_cast<std::size_t>(0.002 / sim.soil.dt_s()));
  sim.run_until(start_s + o.pull_m / pull_speed + 1e-9, observe, every, true);
  series.write();
  if (checkpoints.save_if_stopped(sim)) {
    RunResult stopped;
    stopped.exit_code = checkpoints.exit_code();
    return stopped;
  }
  frames.last(sim);
  // post-peak: the mean over the last fifth of the pull
  double post = 0;
  int count = 0;
  for (const auto& [u, fa] : curve)
    if (u > 0.8 * o.pull_m) post += fa, ++count;
  post /= std::max(1, count);
  io::CsvTable pressure(o.out + "/radial_pressure.csv", {"angle_deg", "at_rest_pa", "at_peak_pa"});
  double mean_rest = 0, mean_peak = 0;
  for (std::size_t k = 0; k < 16; ++k) {
    pressure.add({22.5 * static_cast<double>(k), at_rest[k], at_peak[k]});
    mean_rest += at_rest[k] / 16, mean_peak += at_peak[k] / 16;
  }
  pressure.write();
  // back-calculated K: F_A = gamma H pi D L (1 + K)/2 tan(delta) with the pipe's friction delta
  // (paper 004 eq. 1 with delta 36 deg, as the paper does); from the mean normal stress sigma:
  // sigma = gamma H (1 + K)/2 (the paper: 23 kPa at gamma H 17.9 kPa gives K 1.6)
  const double tan_d = std::tan(asce_delta * pi / 180.0);
  const double k_peak = 2.0 * peak / tan_d - 1.0, k_mean = 2.0 * mean_peak / (gamma * depth) - 1.0;
  auto rel = [](double a, double b) { return 100.0 * (a - b) / b; };
  std::printf("\n%-34s %10s %10s %8s\n", "", "pipedem", "paper", "diff %");
  std::printf("%-34s %10.3f %10.3f %8.1f\n", "peak F'_A", peak, 1.0, rel(peak, 1.0));
  std::printf("%-34s %10.1f %10s %8s\n", "displacement at the peak, mm", 1e3 * peak_at, "9-12", "");
  std::printf("%-34s %10.3f %10.3f %8.1f\n", "post-peak F'_A (last fifth)", post, 0.89, rel(post, 0.89));
  std::printf("%-34s %10.3f %10.3f %8s\n", "ASCE 1984 (K0, delta 36 deg)", asce, 0.474, "");
  std::printf("%-34s %10.2f %10.2f %8.1f\n", "K matching the peak", k_peak, 1.8, rel(k_peak, 1.8));
  std::printf("%-34s %10.2f %10.2f %8.1f\n", "K from the mean normal stress", k_mean, 1.6, rel(k_mean, 1.6));
  std::printf("%-34s %10.0f %10s\n", "mean radial pressure at rest, Pa", mean_rest, "");
  std::printf("%-34s %10.0f %10s\n", "mean radial pressure at peak, Pa", mean_peak, "");
  std::printf("(the band for the reference resolution: peak F'_A within 0.75-1.25; the pull here ends at %.0f mm)\n", 1e3 * o.pull_m);
  const std::string plot =
      "set terminal pngcairo size 1200,550\nset output 'axial_pullout.png'\nset datafile separator ','\nset multiplot layout 1,2\n"
      "set title 'paper 004 fig. 11: normalized axial force'\nset xlabel 'pipe displacement [mm]'\nset ylabel \"F'_A\"\nset grid\n"
      "set offsets 0, 0, graph 0.1, 0\n"  // the paper's peak line inside the frame
      "plot 'pullout.csv' using ($2*1000):4 with lines lw 2 title 'pipedem', " + std::to_string(asce) +
      " with lines dt 2 title 'ASCE 1984', 1.0 with lines dt 3 title 'paper DEM peak'\n"
      "set title 'paper 004 fig. 13: radial pressure on the pipe'\nset xlabel 'angle from the +y springline [deg] (90 crown, 270 invert)'\n"
      "set ylabel 'pressure [Pa]'\nset offsets 0, 0, 0, 0\nplot 'radial_pressure.csv' using 1:2 with linespoints title 'at rest', '' using 1:3 with linespoints title 'at peak'\n"
      "unset multiplot\n";
  if (!io::run_gnuplot(o.out + "/axial_pullout.plt", plot)) std::printf("(no PNG: gnuplot is missing or failed on axial_pullout.plt, left for later)\n");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("wall time %.0f s\n", wall_s);
  // one line for scripts (bench/pullout_accuracy.sh)
  std::printf("key: peak=%.6g peak_at_m=%.6g post_peak=%.6g grains=%zu dt_s=%.6g beam_every=%d wall_s=%.3f\n", peak, peak_at, post,
              sim.soil.particles.size(), sim.soil.dt_s(), sim.beam_every(), wall_s);
  return {peak, peak_at, post, asce, 0};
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
      else if (key == "--bedding") o.bedding_m = args.number();
      else if (key == "--cover") o.cover_m = args.number();
      else if (key == "--pull") o.pull_m = args.number();
      else if (key == "--d-min") o.d_min_m = args.number();
      else if (key == "--d-max") o.d_max_m = args.number();
      else if (key == "--interface-friction") o.interface_friction_deg = args.number();
      else if (key == "--porosity") o.porosity = args.number();
      else if (key == "--wall-friction") o.wall_friction_deg = args.number();
      else if (key == "--rolling-moment") o.rolling_moment = args.number();
      else if (key == "--fine-zone") o.fine_zone_m = args.number();
      else if (key == "--fine-scale") o.fine_scale = args.number();
      else if (key == "--preparation") o.preparation = args.value();
      else if (key == "--packing") o.packing = args.value();
      else if (key == "--seed") o.packing_seed = args.seed();
      else if (key == "--out") o.out = args.value();
      else if (key == "--dt-fraction") o.dt_fraction = args.number();
      else if (key == "--beam-every") o.beam_every = args.beam_every();
      else if (key == "--threads") args.threads();
      else if (key == "--check") o.check = true;
      else if (key == "--dry-run") o.dry_run = true;
      else if (key == "--check-error") o.check_error = true;
      else if (key == "--held-pipe") o.held_pipe = true;
      else if (key == "--pipe-rolling-moment") o.pipe_rolling_moment = args.number();
      else if (key == "--full") {
        o.length_m = 1.0, o.width_m = 2.5, o.bedding_m = 0.7, o.cover_m = 1.15, o.pull_m = 0.2, o.d_min_m = 0.023, o.d_max_m = 0.036;
        o.fine_zone_m = 0.5 * pipe_d;  // paper 004's zone 1; its extent is only in the paper's fig. 2: D / 2 is our reading
      } else if (o.checkpoints.read(args)) continue;
      else
        throw input_error("option", key, "--length, --width, --bedding, --cover, --pull, --d-min, --d-max, --interface-friction, "
                                         "--porosity, --wall-friction, --rolling-moment, --fine-zone, --fine-scale, --preparation, --packing, --seed, --dt-fraction, --beam-every, --out, --threads, "
                                         "--check, --check-error, --held-pipe, --pipe-rolling-moment, --full, --dry-run, --checkpoint-every, --resume");
    }
    // the pipe moves +x by the pull: its trailing end must stay outside the slice
    if (!(o.pull_m > 0.0 && o.pull_m <= pipe_overhang_m)) throw input_error("--pull", o.pull_m, "(0, 0.2] m (the pipe reaches 0.2 m beyond each periodic face)");
    check::in_range("--dt-fraction", o.dt_fraction, 1e-3, 0.9, "[0.001, 0.9] of the stable limit");
    check::in_range("--porosity", o.porosity, 0.3, 0.6, "[0.3, 0.6]");
    if (o.preparation != "expansion" && o.preparation != "deposition") throw input_error("--preparation", o.preparation, "expansion or deposition");
    check::in_range("--interface-friction", o.interface_friction_deg, 0.0, 60.0, "[0, 60] deg");
    check::in_range("--wall-friction", o.wall_friction_deg, 0.0, 60.0, "[0, 60] deg");
    check::in_range("--rolling-moment", o.rolling_moment, 0.0, 10.0, "[0, 10]");
    check::in_range("--pipe-rolling-moment", o.pipe_rolling_moment, 0.0, 10.0, "[0, 10] (0: the grains roll freely on the pipe)");
    if (!(o.width_m > pipe_d + 4 * o.d_max_m)) throw input_error("--width", o.width_m, "> D + 4 d_max");
    if (!(o.bedding_m > 0.5 * pipe_d + 2 * o.d_max_m)) throw input_error("--bedding", o.bedding_m, "> D/2 + 2 d_max (the springline above the floor)");
    if (!(o.cover_m > 0.5 * pipe_d + 2 * o.d_max_m)) throw input_error("--cover", o.cover_m, "> D/2 + 2 d_max");
    check::in_range("--fine-scale", o.fine_scale, 0.2, 1.0, "[0.2, 1] (the ring's grain diameters over the rest's)");
    {
      // the ring stays a diameter of the coarse grains clear of the floor, the cover's surface and the side walls
      const double room = std::min({o.bedding_m, o.cover_m, 0.5 * o.width_m}) - 0.5 * pipe_d - o.d_max_m;
      if (!(o.fine_zone_m >= 0.0 && o.fine_zone_m <= room))
        throw input_error("--fine-zone", o.fine_zone_m, "[0, min(bedding, cover, width / 2) - D/2 - d_max] m (0: none)");
      if (o.fine_zone_m > 0.0 && o.preparation != "expansion")
        throw input_error("--fine-zone", o.fine_zone_m, "0 with --preparation deposition (a poured ring does not stay a ring)");
    }
    std::filesystem::create_directories(o.out);
    std::printf("axial_pullout (paper 004): slice %.2f m (periodic along the pipe) x %.2f m, springline %.2f m above the floor under %.2f m"
                " of cover, pipe D %.3f m t %.4f m pulled at %.0f mm/s to %.0f mm; grains %.0f-%.0f mm, %.0f kg/m^3, E %.0f MPa, "
                "K_T/K_N %.1f, phi %.0f deg, beta_r %.2f, eta_r %.1f, damping %.1f; pipe friction %.0f deg\n",
                o.length_m, o.width_m, o.bedding_m, o.cover_m, pipe_d, pipe_t, 1e3 * pull_speed, 1e3 * o.pull_m, 1e3 * o.d_min_m,
                1e3 * o.d_max_m, grain_density, grain_e / 1e6, stiffness_ratio, phi_micro, beta_r, o.rolling_moment, damping, o.interface_friction_deg);
    if (o.pipe_rolling_moment > 0.0)
      std::printf("  the pipe's contacts resist rolling: beta_r %.2f, eta_r %.2f (--pipe-rolling-moment)\n", beta_r, o.pipe_rolling_moment);
    if (o.fine_zone_m > 0.0)
      std::printf("  zone 1 (paper 004): grains of %.3g times the size within %.3f m of the pipe\n", o.fine_scale, o.fine_zone_m);
    if (o.dry_run) return 0;
    o.checkpoints.check_packing(o.packing);
    const dem::Packing packing = o.packing.empty() ? build_packing(o) : dem::load_packing(o.packing);

    const auto result = run_scene(o, packing, t0);
    if (result.exit_code != 0) return result.exit_code;
    if (o.check_error) {
      // half the step, the pipe every step, the same packing (as strike_slip --check-error)
      Options fine = o;
      fine.dt_fraction = 0.5 * o.dt_fraction;
      fine.beam_every = 1;
      fine.out = o.out + "/check_error";
      fine.checkpoints = {};
      std::filesystem::create_directories(fine.out);
      std::printf("\n--check-error: the same packing at %.3g of the stable limit with the pipe every step (into %s)\n", fine.dt_fraction,
                  fine.out.c_str());
      const auto ref = run_scene(fine, packing, std::chrono::steady_clock::now());
      if (ref.exit_code != 0) return ref.exit_code;
      char what[96];
      std::snprintf(what, sizeof what, "%.3g of the stable limit, the pipe every step", fine.dt_fraction);
      examples::print_error_estimate({{"peak F'_A", result.peak, ref.peak},
                                      {"displacement at the peak [m]", result.peak_at_m, ref.peak_at_m},
                                      {"post-peak F'_A (last fifth)", result.post_peak, ref.post_peak}},
                                     what);
    }
    if (o.check && !(result.peak > 1.1 * result.asce)) {
      std::fprintf(stderr, "check failed: peak F'_A %.3f is not 10 %% above the ASCE value %.3f\n", result.peak, result.asce);
      return 2;
    }
    return 0;
  } catch (const examples::Stopped& s) {
    return examples::stopped_exit(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
