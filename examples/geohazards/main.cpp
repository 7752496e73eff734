// Paper 003's fault and settlement tests in DEM, scaled: a UPVC pipe (DN50) buried 0.3 m deep in
// cohesive grains standing for the silty sand, in the 1.5 m sandbox. Uplift: the right 500 mm of the
// box (x > 1.0 m) rises by 100 mm (the paper's "reverse fault" is this vertical uplift,
// REFERENCES.md). Settlement: the floor of the central 500 mm sinks by the paper's fitted profile,
// 25 or 50 mm at the centre. The pipe's ends are held in translation to their box segments. Key
// numbers: the crown strain peaks beside the measured ones (uplift: +1.12 % at S8, 0.05 m right of
// the fault, -0.39 % at S6, 0.25 m left of it; settlement 25 mm: +0.20 / -0.22 %, 50 mm: +0.31 /
// -0.33 %).
//
//   geohazards [--hazard uplift|settlement25|settlement50|landslide] [--width 0.15] [--d-min 0.012]
//              [--d-max 0.018] [--uplift 0.1] [--speed 0.5]
//              [--bond-strength 140000] [--dt-fraction 0.2] [--settle 0.2] [--bond-at S] [--hold S]
//              [--deposition-friction 35] [--beam-every 0] [--packing FILE] [--seed 3]
//              [--out out/geohazards] [--threads N] [--check] [--check-error] [--full] [--dry-run]
//              [--checkpoint-every S] [--resume CHECKPOINT] [--grain-modulus 5e7] [--rolling-moment 0.3]
//   geohazards --triaxial [--confining 1000,2500,5000] [--sample-width 0.2] [--strain-rate 0.2]
//              [--axial-strain 0.1] [--grain-modulus 5e7] [--rolling-moment 0.3] [the soil's options above]
//
// --triaxial runs the soil in drained triaxial compression instead (triaxial.hpp): its peak
// strength at each confining pressure, fitted to c and phi beside the silty sand's 1210 Pa and
// 34.6 deg (and, with --deposition-friction 0 --grain-modulus 1.5e8 --bond-strength 0
// --confining 25000, paper 004's calibration: phi_peak 45 deg).
//
// --checkpoint-every writes <out>/checkpoint.bin every S seconds of simulated time; SIGINT or
// SIGTERM stops the run at the end of a step with that checkpoint and the outputs so far (exit
// 128 + the signal); --resume continues from it with the same options and --packing (the
// checkpoint holds the observer's series, peaks and frame list too: the outputs are those of a run
// never stopped, in this --out or another).
// A stop signal during the pour writes <out>/pour_checkpoint.bin (also every S seconds of the pour's
// simulated time with --checkpoint-every); --resume with it goes on with the pour, then the run.
//
// Landslide: the side walls of the central 500 mm carry its grains 100 mm across the pipe (+y),
// as paper 003's numerical models move the zone's soil; the ground is cut down to the landslide
// test's burial, 70 mm above the pipe's axis, and the gauges face the slide (the -y springline).
// --uplift sets the movement of each hazard that has one (uplift, landslide). --check-error runs
// the same packing again at half the step with the pipe every step and prints the key numbers'
// differences.
//
// --full is the paper's box (1.5 x 0.5 x 0.5 m of soil) with grains of 0.8-1.2 cm: 350,649 kept at
// the default seed, 57 minutes on 2 cores for the uplift (docs/geohazards.md).
// --dry-run prints the parameters, once checked, and stops before the pour.
// --check (uplift) exits
// non-zero unless the crown's peak tension, within 0.25 m of the fault on the rising side, exceeds
// the peak compression by at least 10 % (paper 003: 1.12 % against 0.39 %).
#include <cstdio>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "../common/checkpoints.hpp"
#include "../common/cli.hpp"
#include "../common/frames.hpp"

#include "scene.hpp"
#include "triaxial.hpp"

namespace {
using namespace geohazards;

/// The strain where the paper's gauges are: the crown, or for the landslide the springline that
/// faces the slide (-y).
double gauged(const beam::ProfilePoint& q, bool slide) { return slide ? q.springline_minus_y_strain : q.crown_strain; }

struct GaugePeaks {
  double tension = 0, tension_x = 0, compression = 0, compression_x = 0;
};
GaugePeaks gauged_peaks(const std::vector<beam::ProfilePoint>& profile, bool slide) {
  GaugePeaks c;
  for (const auto& q : profile) {
    if (gauged(q, slide) > c.tension) c.tension = gauged(q, slide), c.tension_x = q.x_m;
    if (gauged(q, slide) < c.compression) c.compression = gauged(q, slide), c.compression_x = q.x_m;
  }
  return c;
}
/// The gauged strain nearest to x along the pipe.
double gauged_at(const std::vector<beam::ProfilePoint>& profile, double x, bool slide) {
  double best = 1e300, e = 0;
  for (const auto& q : profile)
    if (std::abs(q.x_m - x) < best) best = std::abs(q.x_m - x), e = gauged(q, slide);
  return e;
}

/// What a run gives: the exit code and the key numbers at the full movement.
struct RunResult {
  int exit_code = 0;
  double tension = 0, compression = 0, s6 = 0, s8 = 0;
};

/// One hazard on the packing: `amount_m` is the ground's largest movement (for the profiles).
template <class G>
RunResult run(const Options& o, const dem::Packing& packing, const G& fault, double amount_m, double settle_s,
              std::chrono::steady_clock::time_point t0) {
  const bool slide = o.hazard == "landslide";
  Soil soil = make_soil(o);
  soil.particles = packing.particles;
  soil.time_step.recommended_fraction = o.dt_fraction;
  Simulator<Soil, Pipe, G> sim(soil);
  sim.set_ground(fault, packing.lo_m, Vec3(packing.hi_m.x(), packing.hi_m.y(), packing.hi_m.z() + o.uplift_m + 0.05));
  const beam::LinearElastic upvc{pipe_e, 0.38, pipe_density};
  auto model = beam::Model::straight(Vec3(0, 0, pipe_z), Vec3(box_length, 0, pipe_z), 30,
                                     beam::AnnularSection::from_diameters(pipe_d, pipe_d - 2 * pipe_t), upvc);
  Law surface{o.grain_modulus_pa, stiffness_ratio, std::atan(std::tan(0.6 * phi_soil * pi / 180.0)) * 180.0 / pi};
  PipeSetup<Pipe, Law, Rolling> setup{model, upvc, beam::Newmark{0.5, 0.25, 0.0, 2e-4}, {PipeEnd::pinned, PipeEnd::pinned}, surface, {}};
  setup.beam_every = o.beam_every;
  sim.set_pipe(setup);
  sim.prepare();
  examples::Checkpoints checkpoints(sim, o.checkpoints, o.out + "/checkpoint.bin");
  std::printf("%zu grains, dt %.3g s, pipe every %d steps\n", sim.soil.particles.size(), sim.soil.dt_s(), sim.beam_every());
  const auto every = std::max<std::size_t>(1, static_cast<std::size_t>(0.002 / sim.soil.dt_s()));

  const std::string g = slide ? "springline_minus_y" : "crown";  // the gauged surface
  // The gauges read what changed since the hazard began (paper 003 buries the pipe, then connects
  // its gauges and moves the ground; that they were zeroed then is our assumption): the strains less those of
  // its last observed state before the start, the buried pipe at rest under its soil (written to
  // profile_start.csv at the first observation after it).
  std::vector<beam::ProfilePoint> start;
  double start_time_s = 0.0;
  bool start_written = false;
  auto gauges = [&](const auto& pipe) {
    auto now = beam::pipe_profile(pipe);
    return start.empty() ? now : beam::profile_change(std::move(now), start);
  };
  io::CsvTable series(o.out + "/geohazards.csv", {"time_s", "ground_movement_m", g + "_tension", g + "_compression", "strain_s6", "strain_s8",
                                                  "pipe_contacts"});
  examples::Frames frames(o.out, "geohazards", "pipe", 0.05, sim.time_s());
  bool bonded = false;
  int profile = 1;  // the next of the profiles at a quarter, half and all of the movement
  checkpoints.track(start, start_time_s, start_written, series, frames, bonded, profile);
  const double fractions[3] = {0.25, 0.5, 1.0};
  auto observe = [&](const auto& s) {
    if (!bonded && s.time_s() >= o.bond_at_s) {
      sim.soil.bond_contacts();  // the silty sand's cohesion, on the settled contacts
      bonded = true;
    }
    if (s.time_s() <= settle_s) {
      start = beam::pipe_profile(s.pipe());
      start_time_s = s.time_s();
    } else if (!start_written) {
      beam::write_profile(o.out + "/profile_start.csv", start_time_s, start);
      start_written = true;
    }
    const auto now = gauges(s.pipe());
    const auto c = gauged_peaks(now, slide);
    const double up = s.ground_amount_m();
    series.add({s.time_s(), up, c.tension, c.compression, gauged_at(now, 5 * gauge_spacing, slide), gauged_at(now, 7 * gauge_spacing, slide),
                static_cast<double>(s.pipe_contacts().touching())});
    // the pipe at a quarter, half and all of the movement
    if (profile <= 3 && up >= fractions[profile - 1] * amount_m - 1e-9) {
      beam::write_profile(o.out + "/profile_" + std::to_string(25 * (1 << (profile - 1))) + "pct.csv", s.time_s(), now);
      ++profile;
    }
    if (frames.observe(s)) series.write();
    checkpoints.observe(s);
  };
  sim.run_until(fault.duration_s() + o.hold_s + 1e-9, observe, every, true);
  if (checkpoints.save_if_stopped(sim)) {
    series.write();
    return {checkpoints.exit_code()};
  }
  checkpoints.close();  // the end's observation: not replayed by a resumed run
  observe(sim);
  series.write();
  frames.last(sim);
  // the run ends within a step of the full movement, which the last observation may fall short of
  const auto end = gauges(sim.pipe());
  if (start_written) beam::write_profile(o.out + "/profile_start.csv", start_time_s, start);  // also in a resumed run's --out
  if (profile == 3) beam::write_profile(o.out + "/profile_100pct.csv", sim.time_s(), end);
  beam::write_profile(o.out + "/profile_end.csv", sim.time_s(), end);
  beam::write_pipe_profile(o.out + "/profile_end_total.csv", sim.pipe());  // with the strains of the burial

  const auto c = gauged_peaks(end, slide);
  auto rel = [](double a, double b) { return 100.0 * (a - b) / b; };
  // the measured peaks (paper 003; REFERENCES.md): uplift at S8 and S6, settlement without positions
  const bool uplift = o.hazard == "uplift";
  const double paper_t = uplift ? 1.12 : o.hazard == "settlement50" ? 0.31 : 0.20;
  const double paper_c = uplift ? -0.39 : o.hazard == "settlement50" ? -0.33 : -0.22;
  std::printf("\n%-40s %12s %10s %8s\n", ("at the full " + o.hazard).c_str(), "pipedem", "paper", "diff %");
  const std::string gauge = slide ? "-y springline" : "crown";
  if (slide) {  // paper 003 plots the measured landslide strains (fig. 12) but its text gives no values
    std::printf("%-40s %12.3f %10s\n", "peak -y springline tension, %", 100 * c.tension, "-");
    std::printf("%-40s %12.2f\n", "  at x, m", c.tension_x);
    std::printf("%-40s %12.3f %10s\n", "peak -y springline compression, %", 100 * c.compression, "-");
    std::printf("%-40s %12.2f\n", "  at x, m", c.compression_x);
    std::printf("%-40s %12.3f\n", "-y springline strain at x 0.75 m, %", 100 * gauged_at(end, 0.75, slide));
    std::printf("(paper 003 gives no landslide strains in its text: compare with the ALA springs, soil_springs --paper 003)\n");
  } else {
    std::printf("%-40s %12.3f %10.2f %8.1f\n", "peak crown tension, %", 100 * c.tension, paper_t, rel(100 * c.tension, paper_t));
    std::printf("%-40s %12.2f %10s\n", "  at x, m", c.tension_x, uplift ? "1.05" : "");
    std::printf("%-40s %12.3f %10.2f %8.1f\n", "peak crown compression, %", 100 * c.compression, paper_c, rel(100 * c.compression, paper_c));
    std::printf("%-40s %12.2f %10s\n", "  at x, m", c.compression_x, uplift ? "0.75" : "");
    std::printf("%-40s %12.3f %10s\n", "crown strain at S6 (x 0.75 m), %", 100 * gauged_at(end, 0.75, slide), "");
    std::printf("%-40s %12.3f %10s\n", "crown strain at S8 (x 1.05 m), %", 100 * gauged_at(end, 1.05, slide), "");
    std::printf("(band at the reference resolution: %s within 30 %% of the measured)\n", uplift ? "peak tension" : "both peaks");
  }
  if (!start.empty()) {
    const auto b = gauged_peaks(start, slide);
    std::printf("(the gauges read changes since the hazard began; the buried pipe had %s strains from %.3f %% to %.3f %% before it)\n",
                gauge.c_str(), 100 * b.compression, 100 * b.tension);
  }
  // what the plot marks, by hazard: the fault's or the zone's edges, and the measured peaks
  io::CsvTable measured(o.out + "/measured.csv", {"x_m", "crown_strain_pct"});
  std::string marks, measured_curves = "\n";
  if (uplift) {
    measured.add({0.75, -0.39}), measured.add({1.05, 1.12});  // S6 and S8 at 100 mm
    marks = "set arrow from 1.0, graph 0 to 1.0, graph 1 nohead dt 2\n";
    measured_curves = ", 'measured.csv' using 1:2 with points pt 7 ps 1.5 title 'paper 003, measured at S6 and S8 at the full movement'\n";
  } else if (slide) {  // paper 003 plots the measured landslide strains (fig. 12) but its text gives no values
    marks = "set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 2\nset arrow from 1.0, graph 0 to 1.0, graph 1 nohead dt 2\n";
  } else {  // the settlement's measured peaks come without positions: levels across the pipe, not points at its ends
    measured.add({0.0, paper_t}), measured.add({box_length, paper_t}), measured.add({0.0, paper_c}), measured.add({box_length, paper_c});
    marks = "set key below\n";
    measured_curves =
        ", 'measured.csv' using 1:($2 > 0 ? $2 : 1/0) with lines dt 2 lw 2 lc rgb 'dark-orange' title 'paper 003, measured peak tension', "
        "'measured.csv' using 1:($2 < 0 ? $2 : 1/0) with lines dt 2 lw 2 lc rgb 'dark-red' title 'paper 003, measured peak compression'\n";
  }
  measured.write();
  const std::string mm = std::to_string(static_cast<int>(std::lround(1e3 * o.uplift_m))) + " mm";
  const std::string what = uplift  ? "uplift of the right block by " + mm
                           : slide ? "landslide of the central 500 mm by " + mm + " across the pipe"
                                   : "settlement of the central 500 mm, " + o.hazard.substr(10) + " mm";
  const std::string column = slide ? "13" : "10";
  // the title names the scene that ran (the default, --full or any other size), not a fixed label
  char scene[96];
  std::snprintf(scene, sizeof scene, "DEM, box %.2f m wide, grains %.0f-%.0f mm", o.width_m, 1e3 * o.d_min_m, 1e3 * o.d_max_m);
  const std::string plot =
      "set terminal pngcairo size 1100,600 noenhanced\nset output 'geohazards.png'\nset datafile separator ','\n"
      "set title 'paper 003: " + gauge + " strain along the pipe, " + what + " (" + scene + ")'\n"
      "set xlabel 'x [m] from the left end'\nset ylabel '" + gauge + " strain [%]'\nset grid\n" + marks +
      "plot 'profile_25pct.csv' using 3:($" + column + "*100) with lines lw 2 title '25 %', "
      "'profile_50pct.csv' using 3:($" + column + "*100) with lines lw 2 title '50 %', 'profile_100pct.csv' using 3:($" + column +
      "*100) with lines lw 2 title '100 %'" + measured_curves;
  if (!io::run_gnuplot(o.out + "/geohazards.plt", plot)) std::printf("(no PNG: gnuplot is missing or failed on geohazards.plt, left for later)\n");
  std::printf("wall time %.0f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  RunResult result{0, c.tension, c.compression, gauged_at(end, 0.75, slide), gauged_at(end, 1.05, slide)};
  if (o.check && uplift) {
    // the direction: tension on the rising side near the fault, above the compression
    double t = 0;
    for (const auto& q : end)
      if (q.x_m > fault_x - 0.05 && q.x_m < fault_x + 0.25) t = std::max(t, q.crown_strain);
    if (!(t > 1.1 * -c.compression)) {
      std::fprintf(stderr, "check failed: crown tension %.3g near the fault on the rising side, compression %.3g\n", t, c.compression);
      result.exit_code = 2;
    }
  }
  if (o.check && slide) {
    // the direction (paper 003, sec. 5.3): the slide-facing side most compressed in the middle of
    // the zone, more than 10 % beyond its compression anywhere outside the zone
    double inside = 0, outside = 0;
    for (const auto& q : end) {
      if (q.x_m > 0.6 && q.x_m < 0.9) inside = std::min(inside, gauged(q, true));
      if (q.x_m < 0.5 || q.x_m > 1.0) outside = std::min(outside, gauged(q, true));
    }
    if (!(inside < 1.1 * outside && inside < 0.0)) {
      std::fprintf(stderr, "check failed: -y springline compression %.3g in the zone's middle, %.3g outside the zone\n", inside, outside);
      result.exit_code = 2;
    }
  }
  return result;
}

/// The hazard of the options on the packing.
RunResult run_hazard(const Options& o, const dem::Packing& packing, std::chrono::steady_clock::time_point t0) {
  const double settle_s = o.settle_s;
  if (o.hazard == "uplift")
    return run(o, packing, ground::VerticalDislocation{fault_x, ground::Ramp{o.speed_mps, o.uplift_m, settle_s}}, o.uplift_m, settle_s, t0);
  if (o.hazard == "landslide") {
    // paper 003's landslide test buries the pipe 70 mm (to its axis): the ground above is cut away
    dem::Packing cut = packing;
    const double top = ground_height(o);
    cut.particles.erase_if([&](index_t i) { return cut.particles.position_m(2, i) > top; });
    cut.hi_m.z() = top;
    return run(o, cut, ground::Landslide{0.5, 1.0, ground::Ramp{o.speed_mps, o.uplift_m, settle_s}}, o.uplift_m, settle_s, t0);
  }
  const bool deep = o.hazard == "settlement50";
  // the paper's fits of the measured base settlement over the central 500 mm (REFERENCES.md),
  // reached at the same mean rate as the uplift
  const auto w = deep ? ground::FourierProfile::paper003_50mm(0.75) : ground::FourierProfile::paper003_25mm(0.75);
  ground::Settlement sink{w, 0.5, 1.0, (deep ? 0.05 : 0.025) / o.speed_mps};
  sink.start_s = settle_s;
  sink.grain_radius_m = 0.5 * o.d_max_m;  // the largest grain: the step faces and side walls reach a grain past the settlement
  return run(o, packing, sink, deep ? 0.04925 : 0.02487, settle_s, t0);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    pipedem::io::install_stop_handlers();  // SIGINT, SIGTERM: a checkpoint in the coupled run, a clean exit before it
    examples::Arguments args(argc, argv);
    bool width_given = false;
    while (args.next()) {
      const std::string& key = args.key();
      if (key == "--width") o.width_m = args.number(), width_given = true;
      else if (key == "--d-min") o.d_min_m = args.number();
      else if (key == "--d-max") o.d_max_m = args.number();
      else if (key == "--uplift") o.uplift_m = args.number();
      else if (key == "--speed") o.speed_mps = args.number();
      else if (key == "--bond-strength") o.bond_strength_pa = args.number();
      else if (key == "--hazard") o.hazard = args.value();
      else if (key == "--packing") o.packing = args.value();
      else if (key == "--seed") o.seed = args.seed();
      else if (key == "--out") o.out = args.value();
      else if (key == "--threads") args.threads();
      else if (key == "--check") o.check = true;
      else if (key == "--check-error") o.check_error = true;
      else if (key == "--dry-run") o.dry_run = true;
      else if (key == "--dt-fraction") o.dt_fraction = args.number();
      else if (key == "--settle") o.settle_s = args.number(), o.settle_given = true;
      else if (key == "--bond-at") o.bond_at_s = args.number();
      else if (key == "--hold") o.hold_s = args.number(), o.hold_given = true;
      else if (key == "--deposition-friction") o.deposition_friction_deg = args.number();
      else if (key == "--beam-every") o.beam_every = args.beam_every();
      else if (key == "--full") o.width_m = 0.5, o.d_min_m = 0.008, o.d_max_m = 0.012;
      else if (key == "--grain-modulus") o.grain_modulus_pa = args.number();
      else if (key == "--rolling-moment") o.rolling_moment = args.number();
      else if (key == "--triaxial") o.triaxial = true;
      else if (key == "--confining") o.confining_pa = args.numbers();
      else if (key == "--sample-width") o.sample_width_m = args.number();
      else if (key == "--strain-rate") o.strain_rate_ps = args.number();
      else if (key == "--axial-strain") o.axial_strain = args.number();
      else if (o.checkpoints.read(args)) continue;
      else
        throw input_error("option", key, "--hazard, --width, --d-min, --d-max, --uplift, --speed, --bond-strength, --dt-fraction, "
                                         "--settle, --bond-at, --hold, --deposition-friction, --beam-every, --packing, --seed, --out, --threads, --check, --check-error, --dry-run, --full, --checkpoint-every, --resume, --grain-modulus, --rolling-moment, --triaxial, --confining, --sample-width, "
                                         "--strain-rate, --axial-strain");
    }
    if (o.hazard != "uplift" && o.hazard != "settlement25" && o.hazard != "settlement50" && o.hazard != "landslide")
      throw input_error("--hazard", o.hazard, "uplift, settlement25, settlement50 or landslide");
    check::positive("--uplift", o.uplift_m);
    check::in_range("--speed", o.speed_mps, 1e-3, 2.0, "[0.001, 2] m/s");
    check::non_negative("--bond-strength", o.bond_strength_pa);
    check::in_range("--dt-fraction", o.dt_fraction, 1e-3, 0.9, "[0.001, 0.9] of the stable limit");
    // the landslide's shallow ground is at rest sooner (its loaded packing's collapse is over by
    // 0.1 s, and its surface moves 0.12 mm from 0.15 to 0.2 s: VTK frames, 2026-12-21)
    if (o.hazard == "landslide" && !o.settle_given) o.settle_s = 0.15;
    check::in_range("--settle", o.settle_s, 0.0, 10.0, "[0, 10] s");
    // the bonds form once the collapse is over: at 0.1 s in the landslide, half the settling in the others (0.1 s by default)
    if (o.bond_at_s < 0.0) o.bond_at_s = o.hazard == "landslide" ? std::min(0.1, o.settle_s) : 0.5 * o.settle_s;
    check::in_range("--bond-at", o.bond_at_s, 0.0, o.settle_s, "[0, --settle] s");
    check::in_range("--deposition-friction", o.deposition_friction_deg, 0.0, 89.0, "[0, 89] deg");
    // the soil follows a sinking floor by its weight alone: a settlement's run goes on until it has come down
    if (!o.hold_given) o.hold_s = o.hazard.rfind("settlement", 0) == 0 ? 0.1 : 0.0;
    check::in_range("--hold", o.hold_s, 0.0, 10.0, "[0, 10] s");
    if (!(o.d_max_m >= o.d_min_m && o.d_min_m > 0.002)) throw input_error("--d-min, --d-max", o.d_min_m, "0.002 < d_min <= d_max");
    // the landslide's side walls carry the zone's grains across: the paper's full width by default,
    // so that the wall behind the pipe stops more than two grains short of it
    if (o.hazard == "landslide" && !width_given) o.width_m = 0.5;
    if (!(o.width_m > pipe_d + 4 * o.d_max_m)) throw input_error("--width", o.width_m, "> D + 4 d_max");
    if (o.hazard == "landslide" && !(0.5 * o.width_m > 0.5 * pipe_d + o.uplift_m + 2 * o.d_max_m))
      throw input_error("--width", o.width_m, "> D + 2 (movement + 2 d_max) for the landslide: its moving side wall must stop short of the pipe");
    std::filesystem::create_directories(o.out);
    check::in_range("--grain-modulus", o.grain_modulus_pa, 1e5, 1e12, "[1e5, 1e12] Pa");
    check::non_negative("--rolling-moment", o.rolling_moment);
    if (o.triaxial) {
      for (const double p : o.confining_pa) check::in_range("--confining", p, 1.0, 1e7, "[1, 1e7] Pa each");
      check::in_range("--sample-width", o.sample_width_m, 5 * o.d_max_m, 2.0, "[5 d_max, 2] m");
      check::in_range("--strain-rate", o.strain_rate_ps, 1e-4, 10.0, "[1e-4, 10] /s");
      check::in_range("--axial-strain", o.axial_strain, 1e-3, 0.4, "[0.001, 0.4]");
      if (o.dry_run) throw input_error("--dry-run", "with --triaxial", "a hazard's run (uplift, settlement or landslide)");
      return triaxial(o);
    }
    char movement[96];
    if (o.hazard == "uplift")
      std::snprintf(movement, sizeof movement, "the right block (x > %.2f m) rises %.0f mm at %.2f m/s", fault_x, 1e3 * o.uplift_m, o.speed_mps);
    else if (o.hazard == "landslide")
      std::snprintf(movement, sizeof movement, "the central 500 mm slide %.0f mm across the pipe (+y) at %.2f m/s", 1e3 * o.uplift_m, o.speed_mps);
    else
      std::snprintf(movement, sizeof movement, "the central 500 mm settle by the paper's %s mm profile", o.hazard.substr(10).c_str());
    std::printf("geohazards (paper 003, %s): sandbox %.2f x %.2f m, %.2f m of grains %.0f-%.0f mm (Cundall-Strack E %.0f MPa, phi %.0f deg, "
                "rolling, bonds %.0f Pa), UPVC pipe D %.3f m t %.4f m E %.1f GPa at z = %.2f m (burial %.2f m); %s\n",
                o.hazard.c_str(), box_length, o.width_m, ground_height(o), 1e3 * o.d_min_m, 1e3 * o.d_max_m, o.grain_modulus_pa / 1e6, phi_micro, o.bond_strength_pa, pipe_d,
                pipe_t, pipe_e / 1e9, pipe_z, ground_height(o) - pipe_z, movement);
    std::printf("%.2f s of settling before the ground moves (bonds at %.3g s), %.2f s after it stops\n", o.settle_s, o.bond_at_s, o.hold_s);
    if (o.dry_run) return 0;
    o.checkpoints.check_packing(o.packing);
    const dem::Packing packing = o.packing.empty() ? build_packing(o) : dem::load_packing(o.packing);

    const auto r = run_hazard(o, packing, t0);
    if (r.exit_code != 0 || !o.check_error) return r.exit_code;
    // the same packing at half the step with the pipe every step
    Options fine = o;
    fine.dt_fraction = 0.5 * o.dt_fraction;
    fine.beam_every = 1;
    fine.check = false;
    fine.checkpoints = {};
    fine.out = o.out + "/check_error";
    std::filesystem::create_directories(fine.out);
    const auto q = run_hazard(fine, packing, std::chrono::steady_clock::now());
    char what[96];
    std::snprintf(what, sizeof what, "%.3g of the stable limit, the pipe every step", fine.dt_fraction);
    const std::string gauge = o.hazard == "landslide" ? "-y springline" : "crown";
    examples::print_error_estimate({{"peak " + gauge + " tension", r.tension, q.tension},
                                    {"peak " + gauge + " compression", r.compression, q.compression},
                                    {gauge + " strain at S6 (x 0.75 m)", r.s6, q.s6},
                                    {gauge + " strain at S8 (x 1.05 m)", r.s8, q.s8}},
                                   what);
    return 0;
  } catch (const examples::Stopped& s) {
    return examples::stopped_exit(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
