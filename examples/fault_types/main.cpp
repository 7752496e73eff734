// Paper 002's scene, scaled: an elastic HDPE pipe buried in DEM grains (Cundall-Strack, Yade's law)
// across a vertical, reverse or normal fault, beside the ALA spring baseline of the same scene.
//
//   fault_types [--fault vertical|reverse|normal] [--scale 0.2] [--burial 0.6] [--offset 0.15]
//               [--settle 0.8] [--settle-max 2] [--out out/fault_types] [--vtk-every 0.05] [--dt-fraction 0.2]
//               [--beam-every 0] [--grain-d 0.04] [--seed 2] [--threads N] [--full] [--batch] [--check]
//               [--check-error] [--checkpoint-every S] [--resume CHECKPOINT] [--dry-run]
//
// --scale shrinks the 14 x 1 x 1 m box (and the offset) by that factor along x and the width to
// 0.5 m; the ground stays 1 m deep, grains 4 cm (--grain-d; --seed jitters their lattice another
// way, for ensembles of packings), the pipe 0.125 m. --full is the paper's box (14 x
// 1 x 1 m, 213,312 grains of 4 cm, 753 s on 2 cores for one case) and offset (0.30 m). --batch runs the
// paper's nine cases (vertical, reverse, normal at burial 0.3, 0.6, 0.9 m) one after the other, each
// in its own folder, and prints their key numbers in one table (batch.csv). --check exits non-zero
// unless the DEM pipe is compressed (reverse) or stretched (normal, vertical) with a 10 % margin.
// --check-error runs the case again at half the step with the pipe every step and prints the key
// numbers' differences (the grains settle again at that step: the packing's scatter is in them).
// Prints a progress line; writes fault_types.csv (time series), the pipe profiles of DEM and
// springs, VTK frames of grains and pipe (fault_types.pvd, pipe.pvd) and fault_types.png.
// --checkpoint-every writes <out>/checkpoint.bin every S seconds of simulated time (each batch case
// in its own folder); SIGINT or SIGTERM stops the run at the end of a step with that checkpoint and
// the outputs so far (exit 128 + the signal); --resume continues one case from it with the same
// options (the grains' start is the same every time; the checkpoint holds the observer's series,
// peaks and frame list too: the outputs are those of a run never stopped, in this --out or another).
// --dry-run prints the case's parameters (its grains placed, before they settle) and stops.
// The grains settle without friction for the first half of --settle and with it after; the fault
// sets off once the ground is at rest (paper 002 sec. 2.4: "after confirming that the motion of the
// spherical elements was sufficiently settled"), at --settle at the earliest and --settle-max at the
// latest (examples/common/bedding.hpp; --settle-max equal to --settle: a fixed start).
#include <cstdio>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>
#include <vector>
#include <filesystem>
#include <random>
#include <string>

#include <pipedem/pipedem.hpp>

#include "../common/bedding.hpp"
#include "../common/checkpoints.hpp"
#include "../common/cli.hpp"
#include "../common/frames.hpp"

namespace {
using namespace pipedem;
using Law = contact::CundallStrack;
using Soil = dem::Soil<Law, none, integrate::LocalDamping<>, search::VerletCells>;
using Pipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::Corotational, beam::Newmark>;
// the spring baseline as paper 002 ran it: small displacements, no coupling of axial force and bending
using SpringPipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::SmallDisplacement, beam::Static>;

struct Options {
  std::string fault = "reverse", out = "out/fault_types";
  double scale = 0.2, burial_m = 0.6, offset_m = 0.15, vtk_every_s = 0.05, dt_fraction = 0.2;
  /// friction on at half of settle_s; the fault sets off once the ground is at rest, at settle_s
  /// at the earliest and settle_max_s at the latest [s]
  double settle_s = 0.8, settle_max_s = 2.0;
  double grain_d_m = 0.040;  ///< paper 002's 4 cm; other sizes for the grain-size sweep (bench/diameter_sweep.sh)
  unsigned seed = 2;         ///< the lattice's jitter (an ensemble of packings)
  int beam_every = 0;  ///< DEM steps per pipe step; 0: automatic
  bool full = false, batch = false, check = false, check_error = false, dry_run = false;
  examples::CheckpointOptions checkpoints;
};

/// Key numbers of one case: the peak |M_y| on each side of the fault and the axial force of
/// largest magnitude (signed, tension > 0), for DEM and for springs.
struct Peaks {
  double moment_foot_nm = 0, moment_hanging_nm = 0, axial_n = 0, axial_max_n = 0, axial_min_n = 0;
  /// the same peaks within `near_m` of the fault: in shallow cases the held ends' moments can be
  /// the larger (full scale, vertical at 0.3 m: 1469 N m at the fixed end, 812 near the fault)
  double near_foot_nm = 0, near_hanging_nm = 0;
};
template <class P>
Peaks peaks_of(const P& pipe, double fault_x, double near_m) {
  Peaks k{0, 0, 0, -1e300, 1e300};
  for (const auto& q : beam::pipe_profile(pipe)) {
    const bool foot = q.x_m < fault_x;
    auto& m = foot ? k.moment_foot_nm : k.moment_hanging_nm;
    m = std::max(m, std::abs(q.moment_y_nm));
    if (std::abs(q.x_m - fault_x) <= near_m) {
      auto& near = foot ? k.near_foot_nm : k.near_hanging_nm;
      near = std::max(near, std::abs(q.moment_y_nm));
    }
    if (std::abs(q.axial_force_n) > std::abs(k.axial_n)) k.axial_n = q.axial_force_n;
    k.axial_max_n = std::max(k.axial_max_n, q.axial_force_n);
    k.axial_min_n = std::min(k.axial_min_n, q.axial_force_n);
  }
  return k;
}
struct CaseResult {
  Peaks dem, springs;
  std::size_t grains = 0;
  double wall_s = 0;
  int exit_code = 0;  ///< 128 + the signal's number when a signal stopped the run
};

// paper 002 tables 1 and 2; HDPE density not given (950 kg/m^3, REFERENCES.md)
constexpr double grain_density = 2400.0, grain_e = 3.0e7, grain_nu = 0.15, phi_deg = 35.0;
constexpr double pipe_d = 0.125, pipe_t = 0.0114, pipe_e = 1.0e9, pipe_nu = 0.46, pipe_density = 950.0, coating_f = 0.6;

template <class G>
CaseResult run(const Options& o, const G& fault, double length, double width, double height, double pipe_z) {
  const auto t0 = std::chrono::steady_clock::now();
  const Vec3 lo(0, -0.5 * width, 0), hi(length, 0.5 * width, 1.8 * height);
  Soil soil;
  soil.warn = [](const std::string&) {};
  // Yade's FrictMat as a Cundall-Strack law: K_T / K_N = nu (paper 004 eq. 2-7); zero friction
  // while the grains settle (paper 002 sec. 2.4), then phi
  soil.law = {grain_e, grain_nu, 0.0};
  soil.integrator.coefficient = 0.2;  // Yade's usual NewtonIntegrator damping (not in the paper)
  soil.time_step.recommended_fraction = o.dt_fraction;
  // grains on a jittered lattice, none inside the pipe; about 1.57 x the settled height
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = 0.5 * o.grain_d_m, a = 2.1 * 1.1 * r;
  for (double z = lo.z() + a / 2; z < lo.z() + 1.57 * height; z += a)
    for (double y = lo.y() + a / 2; y < hi.y() - a / 2; y += a)
      for (double x = lo.x() + a / 2; x < hi.x() - a / 2; x += a) {
        const Vec3 p(x + 0.04 * r * u(rng), y + 0.04 * r * u(rng), z);
        if (std::hypot(p.y(), p.z() - pipe_z) < 0.5 * pipe_d + 1.15 * r) continue;
        soil.particles.add(p, r * (1.0 + 0.1 * u(rng)), grain_density);
      }
  Simulator<Soil, Pipe, G> sim(soil);
  sim.set_ground(fault, lo, hi);
  const auto section = beam::AnnularSection::from_diameters(pipe_d, pipe_d - 2 * pipe_t);
  const beam::LinearElastic hdpe{pipe_e, pipe_nu, pipe_density};
  const int elements = std::max(8, static_cast<int>(std::lround(length / 0.05)));
  auto model = beam::Model::straight(Vec3(0, 0, pipe_z), Vec3(length, 0, pipe_z), elements, section, hdpe);
  Law surface{grain_e, grain_nu, std::atan(std::tan(coating_f * phi_deg * pi / 180.0)) * 180.0 / pi};  // mu = tan(f phi), eq. 5
  PipeSetup<Pipe, Law, none> setup{model, hdpe, beam::Newmark{0.5, 0.25, 0.0, 2e-4}, {PipeEnd::fixed, PipeEnd::fixed}, surface};
  setup.beam_every = o.beam_every;
  // at 0.9 m of burial the pipe's invert is 37.5 mm above the floor, less than a grain: no grain
  // lies under it, and without a contact with the floor it sank through it (measured: 0.95 m at
  // full scale). Its nodes rest on the floor as a grain of its radius would (K_N = 2 E r, paper 004 eq. 2).
  setup.wall_stiffness_npm = 2.0 * grain_e * 0.5 * pipe_d;
  sim.set_pipe(setup);
  sim.prepare();
  const auto n = sim.soil.particles.size();
  std::printf("fault_types (paper 002, %s fault, scale %.2f): box %.2f x %.2f m, %zu grains of %.0f mm, pipe D %.3f m at z = %.2f m "
              "(burial %.2f m), %d elements, offset %.2f m at 0.5 m/s once the ground is at rest (%.2f-%.2f s of settling), dt %.3g s, "
              "pipe every %d steps\n",
              o.fault.c_str(), o.full ? 1.0 : o.scale, length, width, n, 1000 * o.grain_d_m, pipe_d, pipe_z, o.burial_m, elements,
              o.offset_m, o.settle_s, o.settle_max_s, sim.soil.dt_s(), sim.beam_every());
  std::fflush(stdout);
  if (o.dry_run) return {};
  std::filesystem::create_directories(o.out);
  examples::Checkpoints checkpoints(sim, o.checkpoints, o.out + "/checkpoint.bin");
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(0.005 / sim.soil.dt_s()));
  io::CsvTable series(o.out + "/fault_types.csv", {"time_s", "offset_m", "kinetic_energy_j", "pipe_contacts", "max_moment_nm",
                                                   "min_moment_nm", "max_axial_force_n", "min_axial_force_n", "max_pipe_uplift_m"});
  examples::Frames frames(o.out, "fault_types", "pipe", o.vtk_every_s, sim.time_s());
  // force-displacement of the nodes at the fault and a quarter of the length to either side
  const auto mid = static_cast<index_t>(elements / 2), quarter = static_cast<index_t>(elements / 4);
  coupling::NodeHistory node_history(o.out + "/node_force_displacement.csv", {mid - quarter, mid, mid + quarter});
  bool friction_on = false;
  auto switch_friction_on = [&] {
    sim.soil.law.friction_angle_deg = phi_deg;
    sim.soil.law.prepare();
    friction_on = true;
  };
  if (examples::observed_since(sim, every, 0.5 * o.settle_s)) switch_friction_on();  // a resumed run past it
  // the spring baseline's ground: ALA springs from the settled ground's bulk density, measured
  // (sphere volumes clipped exactly) in the middle 60 % of the length above and below the pipe's
  // band, and the surface on the foot wall away from the fault; taken as the fault starts, since
  // by the end the moved block has left the measuring boxes partly empty
  const double r_pipe = 0.5 * pipe_d;
  struct GroundState {
    double bulk_kgpm3 = 0, top_m = 0, coordination = 0;
  };
  auto measure_ground = [&](const auto& s) {
    double solid = 0, volume = 0;
    for (const auto& [z0, z1] : {std::pair{0.05, pipe_z - r_pipe - 0.03}, std::pair{pipe_z + r_pipe + 0.03, 0.85 * height}}) {
      if (z1 - z0 < 0.05) continue;
      const Vec3 a(0.2 * length, lo.y() + 0.05, z0), b(0.8 * length, hi.y() - 0.05, z1);
      const double v = (b - a).prod();
      solid += (1.0 - dem::porosity(s.soil.particles, a, b)) * v;
      volume += v;
    }
    return GroundState{grain_density * solid / volume, dem::surface_height_m(s.soil.particles, 0.1 * length, 0.3 * length, lo.y(), hi.y()),
                       dem::coordination_number(s.soil)};
  };
  GroundState ground;
  bool measured = false;
  // the friction switch is the law's, not the checkpoint's: a resumed run throws it again (above)
  checkpoints.track(series, frames, node_history, ground, measured);
  auto observe = [&](const auto& s) {
    if (!friction_on && s.time_s() >= 0.5 * o.settle_s) switch_friction_on();
    const auto prof = beam::pipe_profile(s.pipe());
    double mmax = -1e300, mmin = 1e300, nmax = -1e300, nmin = 1e300, up = -1e300;
    for (const auto& q : prof) {
      mmax = std::max(mmax, q.moment_y_nm);
      mmin = std::min(mmin, q.moment_y_nm);
      nmax = std::max(nmax, q.axial_force_n);
      nmin = std::min(nmin, q.axial_force_n);
      up = std::max(up, q.displacement_m.z());
    }
    series.add({s.time_s(), s.ground_amount_m(), s.soil.particles.kinetic_energy_j(), static_cast<double>(s.pipe_contacts().touching()),
                mmax, mmin, nmax, nmin, up});
    node_history.add(s);
    if (frames.observe(s)) {
      series.write();
      node_history.write();
    }
    checkpoints.observe(s);
  };
  try {
    // the ground let come to rest (at least --settle, at most --settle-max), then measured for the
    // springs, then the fault (a resumed run past the start has both in its checkpoint)
    examples::bed_in(sim, o.settle_s, observe, every, "", lo, hi);
    if (!sim.stopped() && !measured) {
      ground = measure_ground(sim);
      measured = true;
    }
    if (!sim.stopped()) sim.run_until(sim.ground().duration_s() + 0.05, observe, every, true);
  } catch (const instability_error& e) {
    series.write();
    throw;
  }
  series.write();
  node_history.write();
  if (checkpoints.save_if_stopped(sim)) {
    CaseResult stopped;
    stopped.exit_code = checkpoints.exit_code();
    return stopped;
  }
  frames.last(sim);
  beam::write_pipe_profile(o.out + "/profile_dem.csv", sim.pipe());
  coupling::write_pipe_loads(o.out + "/pipe_loads.csv", sim);

  // the spring baseline of the same scene, on the ground measured as the fault started (before it,
  // once the ground came to rest: every run that gets here has measured it)
  const double bulk = ground.bulk_kgpm3, top = ground.top_m;
  std::size_t outside = 0;
  for (index_t i = 0; i < n; ++i) {
    const Vec3 x = sim.soil.particles.position_m.col(i);
    outside += x.x() < lo.x() - 0.2 || x.x() > hi.x() + 0.2 || std::abs(x.y()) > 0.5 * width + 0.05 || x.z() < lo.z() - 0.2 || x.z() > hi.z();
  }
  std::printf("grains outside the container at the end: %zu of %zu\n", outside, n);
  const double burial = top - pipe_z;
  std::printf("settled ground as the fault started: bulk density %.0f kg/m^3 (porosity %.3f; paper 002: 0.490), coordination %.2f, "
              "surface at z = %.3f m, burial %.3f m\n",
              bulk, 1.0 - bulk / grain_density, ground.coordination, top, burial);
  auto springs = soil::Springs::ala({pipe_d, std::max(burial, 0.5 * pipe_d), bulk * 9.81, phi_deg});
  Simulator<soil::Springs, SpringPipe, G> baseline(springs, model, hdpe, fault);
  baseline.run((fault.duration_s() - fault.offset.start_s) / 60.0, {}, fault.duration_s());  // its own clock: the fault as built
  beam::write_pipe_profile(o.out + "/profile_springs.csv", baseline.pipe());
  const double near = 0.15 * length;  // 2.1 m at full scale
  CaseResult result{peaks_of(sim.pipe(), 0.5 * length, near), peaks_of(baseline.pipe(), 0.5 * length, near), n, 0.0};
  const auto& d = result.dem;
  const auto& sp = result.springs;
  std::printf("%-8s %14s %14s %12s %12s   within %.2f m of the fault: |M| foot, hanging N m\n", "", "|M| foot N m", "|M| hang. N m",
              "N max N", "N min N", near);
  std::printf("%-8s %14.1f %14.1f %12.1f %12.1f   %10.1f %10.1f\n%-8s %14.1f %14.1f %12.1f %12.1f   %10.1f %10.1f\n", "DEM",
              d.moment_foot_nm, d.moment_hanging_nm, d.axial_max_n, d.axial_min_n, d.near_foot_nm, d.near_hanging_nm, "springs",
              sp.moment_foot_nm, sp.moment_hanging_nm, sp.axial_max_n, sp.axial_min_n, sp.near_foot_nm, sp.near_hanging_nm);
  char scale[48];  // the nominal burial: the settled one is printed above
  if (o.scale >= 1.0) std::snprintf(scale, sizeof scale, "full scale, burial %.2g m", o.burial_m);
  else std::snprintf(scale, sizeof scale, "scale %.2g, burial %.2g m", o.scale, o.burial_m);
  const std::string plot =
      "set terminal pngcairo size 1200,800\nset output 'fault_types.png'\nset datafile separator ','\n"
      "set multiplot layout 2,1 title 'paper 002 (" + o.fault + " fault, " + scale + "): DEM against ALA springs'\n"
      "set ylabel 'M_y [N m]'\nplot 'profile_dem.csv' using 3:8 with lines lw 2 title 'DEM', 'profile_springs.csv' using 3:8 with lines title 'springs'\n"
      "set ylabel 'N [N]'\nset xlabel 'x [m]'\nplot 'profile_dem.csv' using 3:7 with lines lw 2 title 'DEM', 'profile_springs.csv' using 3:7 with lines title 'springs'\n"
      "unset multiplot\n";
  if (!io::run_gnuplot(o.out + "/fault_types.plt", plot)) std::printf("(no PNG: gnuplot is missing or failed on fault_types.plt, left for later)\n");
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("wall time %.0f s\n", result.wall_s);
  std::printf("key: moment_foot=%.6g moment_hanging=%.6g axial=%.6g grains=%zu dt_s=%.6g beam_every=%d wall_s=%.3f\n", d.moment_foot_nm,
              d.moment_hanging_nm, d.axial_n, n, sim.soil.dt_s(), sim.beam_every(), result.wall_s);
  return result;
}

CaseResult run_case(Options o, const std::string& fault, double burial) {
  o.fault = fault;
  o.burial_m = burial;
  const double length = 14.0 * o.scale, width = o.full ? 1.0 : 0.5, height = 1.0;  // the paper's 1 m of ground
  if (!(o.burial_m > 0.5 * pipe_d && o.burial_m < height - 0.5 * pipe_d - 0.02))
    throw input_error("--burial", o.burial_m, "between the pipe radius and the ground height less the radius and 2 cm");
  const double pipe_z = height - o.burial_m;
  const ground::Ramp ramp{0.5, o.offset_m, std::max(o.settle_s, o.settle_max_s)};  // the latest start; bed_in moves it to the rest
  if (fault == "vertical") return run(o, ground::VerticalDislocation{0.5 * length, ramp}, length, width, height, pipe_z);
  if (fault == "reverse" || fault == "normal")
    return run(o, ground::DipSlip{0.5 * length, pipe_z, 45.0, fault == "reverse" ? ground::Sense::reverse : ground::Sense::normal, ramp},
               length, width, height, pipe_z);
  throw input_error("--fault", fault, "vertical, reverse or normal");
}
}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    examples::Arguments args(argc, argv);
    while (args.next()) {
      const std::string& key = args.key();
      if (key == "--fault") o.fault = args.value();
      else if (key == "--scale") o.scale = args.number();
      else if (key == "--burial") o.burial_m = args.number();
      else if (key == "--offset") o.offset_m = args.number();
      else if (key == "--settle") o.settle_s = args.number();
      else if (key == "--settle-max") o.settle_max_s = args.number();
      else if (key == "--out") o.out = args.value();
      else if (key == "--vtk-every") o.vtk_every_s = args.number();
      else if (key == "--full") o.full = true;
      else if (key == "--batch") o.batch = true;
      else if (key == "--check") o.check = true;
      else if (key == "--check-error") o.check_error = true;
      else if (key == "--dry-run") o.dry_run = true;
      else if (key == "--dt-fraction") o.dt_fraction = args.number();
      else if (key == "--beam-every") o.beam_every = args.beam_every();
      else if (key == "--grain-d") o.grain_d_m = args.number();
      else if (key == "--seed") o.seed = args.seed();
      else if (key == "--threads") args.threads();
      else if (o.checkpoints.read(args)) continue;
      else
        throw input_error("option", key, "--fault, --scale, --burial, --offset, --settle, --settle-max, --out, --vtk-every, --dt-fraction, --beam-every, "
                                         "--grain-d, --seed, --threads, --full, --batch, --check, --check-error, --dry-run, --checkpoint-every, --resume");
    }
    if (o.full) {
      o.scale = 1.0;
      o.offset_m = 0.30;
    }
    check::in_range("--scale", o.scale, 0.05, 1.0, "[0.05, 1]");
    check::in_range("--grain-d", o.grain_d_m, 0.01, 0.08, "[0.01, 0.08] m");
    check::in_range("--dt-fraction", o.dt_fraction, 1e-3, 0.9, "[0.001, 0.9] of the stable limit");
    check::non_negative("--settle", o.settle_s);
    check::non_negative("--settle-max", o.settle_max_s);
    if (o.batch && !o.checkpoints.resume.empty())
      throw input_error("--resume", o.checkpoints.resume, "one case (--fault, --burial), not --batch: a batch case resumes on its own");
    if (o.batch && o.dry_run) throw input_error("--dry-run", "with --batch", "one case (--fault, --burial)");
    if (!o.batch) {
      const auto r = run_case(o, o.fault, o.burial_m);
      if (r.exit_code != 0 || o.dry_run) return r.exit_code;
      if (o.check_error) {
        // the same scene at half the step with the pipe every step; the grains settle again at that
        // step, so the difference also holds the packing's scatter (docs/accuracy.md)
        Options fine = o;
        fine.dt_fraction = 0.5 * o.dt_fraction;
        fine.beam_every = 1;
        fine.out = o.out + "/check_error";
        fine.checkpoints = {};
        const auto q = run_case(fine, o.fault, o.burial_m);
        if (q.exit_code != 0) return q.exit_code;
        char what[128];
        std::snprintf(what, sizeof what, "%.3g of the stable limit, the pipe every step", fine.dt_fraction);
        examples::print_error_estimate({{"DEM: peak |M_y| on the foot wall [N m]", r.dem.moment_foot_nm, q.dem.moment_foot_nm},
                                        {"DEM: peak |M_y| on the hanging wall [N m]", r.dem.moment_hanging_nm, q.dem.moment_hanging_nm},
                                        {"DEM: axial force of largest magnitude [N]", r.dem.axial_n, q.dem.axial_n}},
                                       what, false);
      }
      if (o.check) {
        // the direction: reverse compresses the pipe, normal and vertical stretch it (paper 002)
        const double c = -r.dem.axial_min_n, t = r.dem.axial_max_n;
        const bool ok = o.fault == "reverse" ? c > 1.1 * std::max(t, 0.0) : t > 1.1 * std::max(c, 0.0);
        if (!ok) {
          std::fprintf(stderr, "check failed: %s fault, most compressive %.1f N, most tensile %.1f N\n", o.fault.c_str(), -c, t);
          return 2;
        }
      }
      return 0;
    }
    // the nine cases of paper 002 as one batch, each in its own folder
    const std::string root = o.out;
    io::CsvTable table(root + "/batch.csv", {"fault", "burial_m", "grains", "dem_moment_foot_nm", "dem_moment_hanging_nm", "dem_axial_n",
                                             "springs_moment_foot_nm", "springs_moment_hanging_nm", "springs_axial_n", "wall_s",
                                             "dem_near_fault_moment_foot_nm", "dem_near_fault_moment_hanging_nm",
                                             "springs_near_fault_moment_foot_nm", "springs_near_fault_moment_hanging_nm"});
    std::vector<std::pair<std::string, CaseResult>> all;
    const char* faults[] = {"vertical", "reverse", "normal"};
    for (int f = 0; f < 3; ++f)
      for (const double h : {0.3, 0.6, 0.9}) {
        Options c = o;
        char dir[64];
        std::snprintf(dir, sizeof dir, "/%s_%.1f", faults[f], h);
        c.out = root + dir;
        const auto r = run_case(c, faults[f], h);
        if (r.exit_code != 0) return r.exit_code;
        table.add({static_cast<double>(f), h, static_cast<double>(r.grains), r.dem.moment_foot_nm, r.dem.moment_hanging_nm, r.dem.axial_n,
                   r.springs.moment_foot_nm, r.springs.moment_hanging_nm, r.springs.axial_n, r.wall_s, r.dem.near_foot_nm,
                   r.dem.near_hanging_nm, r.springs.near_foot_nm, r.springs.near_hanging_nm});
        table.write();
        all.emplace_back(std::string(faults[f]) + " " + std::to_string(h).substr(0, 3), r);
      }
    std::printf("\npaper 002, nine cases (fault 0 vertical, 1 reverse, 2 normal in batch.csv)\n%-14s %10s %10s %10s | %10s %10s %10s\n", "case",
                "DEM |M|ft", "|M|hw", "N", "springs", "|M|hw", "N");
    for (const auto& [name, r] : all)
      std::printf("%-14s %10.0f %10.0f %10.0f | %10.0f %10.0f %10.0f\n", name.c_str(), r.dem.moment_foot_nm, r.dem.moment_hanging_nm,
                  r.dem.axial_n, r.springs.moment_foot_nm, r.springs.moment_hanging_nm, r.springs.axial_n);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
