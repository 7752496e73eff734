// Paper 000's scene, scaled: a steel pipe (bilinear, Newmark with Rayleigh damping) in DEM grains
// (linear springs and dashpots, Coulomb friction, rolling resistance) across a reverse fault
// dipping 61 and 45 deg, the hanging wall (x > fault) moving up the dip at 1 m/s.
//
//   reverse_fault [--dip 61|45|both] [--length 2.4] [--width 0.5] [--height 0.8] [--burial 0.4]
//                 [--offsets 0.1,0.2] [--d-min 0.03] [--d-max 0.06] [--grain-density 2650]
//                 [--rolling 0.5] [--step-fraction 0.4] [--settle 0.05] [--settle-max 0] [--beam-every 0]
//                 [--packing FILE]
//                 [--out out/reverse_fault] [--threads N] [--check] [--check-error] [--full]
//                 [--dry-run] [--report] [--checkpoint-every S] [--resume CHECKPOINT]
//
// --checkpoint-every writes <out>/dip<dip>_checkpoint.bin every S seconds of simulated time; SIGINT
// or SIGTERM stops the run at the end of a step with that checkpoint and the outputs so far (exit
// 128 + the signal); --resume continues one dip (--dip 61 or 45) from it with the same options and
// --packing (the checkpoint holds the observer's series, peaks and frame list too: the outputs are
// those of a run never stopped, in this --out or another).
// A stop signal during the pour writes <out>/pour_checkpoint.bin (also every S seconds of the pour's
// simulated time with --checkpoint-every); --resume with it goes on with the pour, then the run.
//
// --check-error runs the same packing again at half the step with the pipe every step and prints
// the peak strains' differences (an estimate of the step's and the subcycling's error).
//
// --full is the paper's ground, 12 m x 0.8 m x 2 m of 2-6 cm grains (the particle count follows
// from the porosity: 230,810 from the fixed cloud; the paper's 3.14 M do not fit), 100 elements of 12 cm, burial
// 1.0 m (not given in the paper), offsets 0.2 and 0.4 m.
// The packing is built once (random cloud, deposition under gravity, the pipe's volume emptied,
// the bed brought to rest on the held pipe) and saved as packing.txt; --packing reuses it. --check exits non-zero unless the 45 deg fault
// gives a peak compressive strain at least 10 % above the 61 deg one and compression lies on the
// foot wall. --dry-run prints these parameters, once checked, and stops before the pour.
//
// --report runs nothing: it reads the profiles that earlier runs of these dips wrote into --out
// (profile_dip<dip>_offset<mm>mm.csv) and prints the key numbers, the 45 / 61 ratio, --check's
// verdict and the plot from them, as a run of both dips would. At full scale a dip takes hours, so
// each can run as a process of its own (or on another machine) into one --out, then --report.
#include <cstdio>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "../common/bedding.hpp"
#include "../common/checkpoints.hpp"
#include "../common/cli.hpp"
#include "../common/frames.hpp"


namespace {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
using Rolling = contact::YadeRolling;
using Soil = dem::Soil<Law, Rolling, integrate::VelocityVerlet, search::VerletCells>;
using Pipe = beam::Pipe<beam::EulerBernoulli, beam::BilinearSteel, beam::Corotational, beam::Newmark>;
using Sim = Simulator<Soil, Pipe, ground::DipSlip>;
// Deposition only: the paper's springs and friction without its dashpots, energy taken out by local
// damping instead, so that the step is set by the springs (about 10x the damped step): a packing's
// history does not matter, only its state at rest.
using DepositionSoil = dem::Soil<Law, Rolling, integrate::LocalDamping<>, search::VerletCells>;

struct Options {
  std::vector<double> dips{61.0, 45.0}, offsets_m{0.1, 0.2};
  double length_m = 2.4, width_m = 0.5, height_m = 0.8, burial_m = 0.4;
  double d_min_m = 0.03, d_max_m = 0.06, grain_density = 2650.0, rolling = 0.5, step_fraction = 0.4;
  /// The ground still, the pipe in place, at least settle_s and until the soil is at rest (examples::bed_in), at
  /// most settle_max_s [s]; then the fault sets off. settle_max_s 0 (the default): = settle_s, a fixed
  /// start (the bedding to rest makes each dip of the scaled default about 2.4 times as long).
  double settle_s = 0.05, settle_max_s = 0.0;
  int beam_every = 0;  ///< DEM steps per pipe step; 0: automatic
  std::string packing, out = "out/reverse_fault";
  bool check = false, check_error = false, dry_run = false, report = false;
  examples::CheckpointOptions checkpoints;
};

// paper 000, table 1 (grains) and table 2 (pipe); grain density not given: 2650 kg/m^3 (REFERENCES.md)
Law paper_law() {
  Law law;
  law.normal_stiffness_npm = 1.59e6;
  law.tangential_stiffness_npm = 4.53e5;
  law.normal_damping_nspm = 8.53e2;
  law.tangential_damping_nspm = 4.56e2;
  law.friction_coefficient = 0.5;
  law.no_tension = true;
  return law;
}
constexpr double pipe_do = 0.1778, pipe_di = 0.1690, element_m = 0.12;
/// Table 2's elements of 12 cm along the pipe (100 over the paper's 12 m), at least 4.
int pipe_elements(double length_m) { return std::max(4, static_cast<int>(std::lround(length_m / element_m))); }
// Rayleigh damping alpha 1.631 1/s, beta 0.1083e-3 s (the paper prints "0.1083 x 10^3", REFERENCES.md)
constexpr double rayleigh_alpha = 1.631, rayleigh_beta = 0.1083e-3;

template <class S = Soil>
S make_soil(const Options& o) {
  S soil;
  soil.law = paper_law();
  // "rolling constant 0.5" is not defined further: Yade's form with beta_r = eta_r = 0.5 (an option)
  soil.rolling = {.stiffness_coefficient = o.rolling, .moment_coefficient = o.rolling};
  soil.time_step.recommended_fraction = o.step_fraction;
  soil.warn = [](const std::string& s) { std::printf("note: %s\n", s.c_str()); };
  return soil;
}

/// The steel pipe along x at the burial depth, its ends fixed to the end walls; `surface` its contact law.
PipeSetup<Pipe, Law, Rolling> pipe_setup(const Options& o, const Law& surface) {
  const double pipe_z = o.height_m - o.burial_m;
  const beam::BilinearSteel steel{};  // table 2: E 2e11, E_t 1.4e9, yield +-2.41e8 Pa; density 7850 kg/m^3
  const auto section = beam::AnnularSection::from_diameters(pipe_do, pipe_di);
  auto model = beam::Model::straight(Vec3(0, 0, pipe_z), Vec3(o.length_m, 0, pipe_z), pipe_elements(o.length_m), section,
                                     beam::LinearElastic{steel.young_modulus_pa, 0.3, steel.density_kgm3});
  PipeSetup<Pipe, Law, Rolling> setup{model, steel, beam::Newmark{0.5, 0.25, rayleigh_alpha, rayleigh_beta}, {PipeEnd::fixed, PipeEnd::fixed}, surface, {}};
  setup.beam_every = o.beam_every;
  return setup;
}

Vec3 box_lo(const Options& o) { return {0.0, -0.5 * o.width_m, 0.0}; }
Vec3 box_hi(const Options& o) { return {o.length_m, 0.5 * o.width_m, o.height_m}; }

/// The deposition's soil: the paper's springs without its dashpots, local damping 0.7.
DepositionSoil deposition_soil(const Options& o) {
  auto soil = make_soil<DepositionSoil>(o);
  soil.law.normal_damping_nspm = soil.law.tangential_damping_nspm = 0.0;
  soil.integrator.coefficient = 0.7;
  soil.time_step.recommended_fraction = 0.4;
  return soil;
}
using BeddingSim = Simulator<DepositionSoil, Pipe, ground::Still>;

/// Random cloud, sedimentation under gravity in the closed container, the pipe's volume emptied,
/// then the bed brought to rest on the pipe held in place; saved to out/packing.txt.
/// The emptied hole is up to a grain's radius wider than the pipe (the grains that reached into it
/// were removed), and the bed above it falls onto the pipe. In the run's physics that fall takes
/// 0.4-0.5 s at the run's step (docs/reverse_fault.md, "The start"); in the deposition's it is done
/// at a step 23 (scaled) to 42 (--full) times as large, so that the bed no longer falls onto the pipe in the run.
dem::Packing build_packing(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto soil = deposition_soil(o);
  const Vec3 lo = box_lo(o), hi = box_hi(o);
  const double cloud_fraction = 0.35, settled_fraction = 0.6;
  const Vec3 cloud_hi(hi.x(), hi.y(), lo.z() + o.height_m * settled_fraction / cloud_fraction);
  soil.walls = walls::box(lo, cloud_hi, 0b011111);
  const auto sizes = dem::SizeDistribution::uniform_diameter(o.d_min_m, o.d_max_m);
  dem::CloudSettings cloud{.lo_m = lo, .hi_m = cloud_hi, .solid_fraction = cloud_fraction, .density_kgm3 = o.grain_density, .seed = 11};
  const auto c = dem::random_cloud(soil.particles, sizes, cloud);
  std::printf("packing: %zu grains of %.0f-%.0f mm in a cloud of %.2f x %.2f x %.2f m\n", c.placed, 1e3 * o.d_min_m, 1e3 * o.d_max_m,
              o.length_m, o.width_m, cloud_hi.z());
  // two bodies, two kinds of checkpoint: the pour's soil, then the bedding's simulator
  const std::string path = examples::pour_checkpoint_path(o.out), bedding_kind = std::string(examples::pour_checkpoint_kind) + " (the bed on the held pipe)";
  const bool resume_bedding = o.checkpoints.resumes_pour() && io::checkpoint_kind(o.checkpoints.resume) == bedding_kind;
  examples::PourCheckpoints checkpoints(soil, o.checkpoints, path);
  auto report = examples::settle_progress(0.02);
  // at most 2 s for the default 0.8 m of ground, longer in proportion for a deeper one: the paper's
  // 2 m (--full) had a kinetic energy ratio of 5.1e-2 at 1.81 s, the 0.8 m one 1.3e-4 at 2 s
  const double depth_scale = std::max(1.0, o.height_m / Options{}.height_m);
  const double pipe_z = o.height_m - o.burial_m;
  if (!resume_bedding) {
    const auto r = dem::settle(soil, {.max_time_s = 2.0 * depth_scale, .kinetic_energy_ratio = 1e-5, .unbalanced_force_ratio = 0.02, .min_time_s = 0.2},
                               [&] { soil.step(); }, [&](const dem::SettleReport& s) { report(s), checkpoints.observe(s); }, checkpoints.from());
    checkpoints.save_if_stopped(r, "while the packing was built");
    std::printf("\n  deposited in %.3f s (%zu steps of %.3g s)%s\n", r.time_s, r.steps, soil.dt_s(), r.converged ? "" : " (not fully at rest)");
    std::printf("  coordination %.2f (the deposited bed)\n", dem::coordination_number(soil));
    // the ground: grains below the target height; then the pipe's volume emptied
    soil.particles.erase_if([&](index_t i) { return soil.particles.position_m(2, i) > o.height_m; });
    dem::remove_inside(soil.particles, {Vec3(0, 0, pipe_z), Vec3(1, 0, pipe_z), 0.5 * pipe_do});
  }
  // the bed on the pipe, held by its fixed ends, in the deposition's physics (resumed in this phase,
  // the simulator is set up on the cloud and the checkpoint read over it)
  auto bed_soil = deposition_soil(o);
  bed_soil.particles = std::move(soil.particles);  // the pour is done with them (at --full, 20 MB not copied)
  bed_soil.particles.velocity_mps.setZero();
  bed_soil.particles.spin_radps.setZero();
  BeddingSim bed(std::move(bed_soil));
  bed.set_ground({}, lo, Vec3(hi.x(), hi.y(), hi.z() + 0.6));
  bed.set_pipe(pipe_setup(o, bed.soil.law));
  bed.prepare();
  examples::PourCheckpoints<BeddingSim> bedding(bed, o.checkpoints, path, bedding_kind);
  std::printf("  the bed on the pipe (held at its ends), in the deposition's physics\n");
  auto bed_report = examples::settle_progress(0.02);
  // closer to rest than the pour: a grain that the local damping lets creep under 1 % of its weight
  // unbalanced accelerates under the run's dashpots (at 1e-5 / 0.02 the default's run started at a
  // kinetic energy ratio of 2.4e-4 at 50 ms, at 1e-6 / 0.003 at 2.7e-5; docs/reverse_fault.md)
  const auto b = dem::settle(bed.soil, {.max_time_s = 3.0 * depth_scale, .kinetic_energy_ratio = 1e-6, .unbalanced_force_ratio = 0.003, .min_time_s = 0.1},
                             [&] { bed.step(); }, [&](const dem::SettleReport& s) { bed_report(s), bedding.observe(s); }, bedding.from());
  bedding.save_if_stopped(b, "while the bed came to rest on the pipe");
  std::printf("\n  at rest on the pipe in %.3f s (%zu steps)%s\n", b.time_s, b.steps, b.converged ? "" : " (not fully at rest)");
  auto& p = bed.soil.particles;
  p.velocity_mps.setZero();
  p.spin_radps.setZero();
  const double n = dem::porosity(p, Vec3(lo.x() + 0.1, lo.y() + 0.1, 0.1), Vec3(hi.x() - 0.1, hi.y() - 0.1, pipe_z - 0.5 * pipe_do - 0.05));
  std::printf("  ground: %zu grains, porosity %.3f below the pipe, coordination %.2f, %.0f s\n", p.size(), n, dem::coordination_number(bed.soil),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  // the springs that hold the bed at rest go with it: without them every contact starts with no
  // tangential force, and the bed sets itself moving (docs/reverse_fault.md, "The start")
  const std::string file = o.out + "/packing.txt";
  dem::save_packing(file, p, lo, hi, bed.soil.contact_springs());
  coupling::save_pipe_start(coupling::pipe_start_path(file), {bed.pipe().displacements(), bed.pipe_contacts().springs()}, p);  // the pipe as the bed bent it
  checkpoints.done();
  return dem::load_packing(file);  // as a run with --packing reads it: the same bits either way
}

struct Peaks {
  double compression = 0, compression_x = 0, tension = 0, tension_x = 0;
  void add(double x_m, double strain) {
    if (strain < compression) compression = strain, compression_x = x_m;
    if (strain > tension) tension = strain, tension_x = x_m;
  }
};
/// The peak crown and invert strains along the pipe, and where they are.
Peaks strain_peaks(const Pipe& pipe) {
  Peaks p;
  for (const auto& q : beam::pipe_profile(pipe)) p.add(q.x_m, q.crown_strain), p.add(q.x_m, q.invert_strain);
  return p;
}

std::string profile_path(const Options& o, double dip, double offset_m) {
  return o.out + "/profile_dip" + std::to_string(static_cast<int>(dip)) + "_offset" +
         std::to_string(std::lround(1000 * offset_m)) + "mm.csv";
}

/// strain_peaks of a profile that an earlier run wrote (beam::write_pipe_profile's columns), for --report.
Peaks profile_peaks(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw input_error("--report", path, "a profile that a run of this dip wrote at this offset into --out");
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end()) throw input_error("--report", path, "a profile with the columns x_m, crown_strain and invert_strain");
    return static_cast<std::size_t>(at - names.begin());
  };
  const std::size_t x = column("x_m"), crown = column("crown_strain"), invert = column("invert_strain");
  Peaks p;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    if (row.size() != names.size()) throw input_error("--report", path, "rows as long as the header");
    p.add(row[x], row[crown]), p.add(row[x], row[invert]);
  }
  return p;
}

/// One dip's peaks at each offset; exit_code 128 + the signal's number if a signal stopped it.
struct DipResult {
  std::map<double, Peaks> by_offset;
  int exit_code = 0;
};

/// One dip: the packing around the pipe (started as `pipe_start` says, if given: bent as the bed
/// left it, its contacts with their springs), the fault at mid-length through the pipe axis.
DipResult run_dip(const Options& o, const dem::Packing& packing, const std::optional<coupling::PipeStart>& pipe_start, double dip) {
  Soil soil = make_soil(o);
  soil.particles = packing.particles;
  soil.adopt_contact_springs(packing.springs);  // none in a packing file of version 1
  const double pipe_z = o.height_m - o.burial_m;
  const double x_f = 0.5 * o.length_m;
  // the start at the latest; examples::bed_in moves it earlier once the bed is at rest
  const ground::DipSlip fault{x_f, pipe_z, dip, ground::Sense::reverse, ground::Ramp{1.0, o.offsets_m.back(), o.settle_max_s}};
  Sim sim(soil);
  sim.set_ground(fault, packing.lo_m, Vec3(packing.hi_m.x(), packing.hi_m.y(), packing.hi_m.z() + 0.6));
  auto setup = pipe_setup(o, paper_law());
  if (pipe_start) setup.start = *pipe_start;
  sim.set_pipe(setup);
  sim.prepare();
  const int elements = pipe_elements(o.length_m);
  std::printf("dip %.0f deg: %zu grains, pipe %d elements of %.2f m at depth %.2f m, dt %.3g s (%.2f of the limit), pipe every %d steps\n",
              dip, sim.soil.particles.size(), elements, o.length_m / elements, o.burial_m, sim.soil.dt_s(),
              sim.soil.dt_s() / sim.soil.setup_time_step_limit_s(), sim.beam_every());
  const std::string tag = "dip" + std::to_string(static_cast<int>(dip));
  examples::Checkpoints checkpoints(sim, o.checkpoints, o.out + "/" + tag + "_checkpoint.bin");
  io::CsvTable series(o.out + "/" + tag + "_series.csv",
                      {"time_s", "offset_m", "min_strain", "max_strain", "min_axial_force_n", "pipe_contacts"});
  examples::Frames frames(o.out, tag, tag + "_pipe", 0.05, sim.time_s());
  std::vector<Peaks> reached;  // the peaks at each offset reached, in order
  checkpoints.track(series, frames, reached);
  auto observe = [&](const Sim& s) {
    const auto p = strain_peaks(s.pipe());
    double n_min = 0;
    for (const auto& q : beam::pipe_profile(s.pipe())) n_min = std::min(n_min, q.axial_force_n);
    series.add({s.time_s(), s.ground_amount_m(), p.compression, p.tension, n_min, static_cast<double>(s.pipe_contacts().touching())});
    if (frames.observe(s)) series.write();
    // within two steps' slip of the offset: the run ends within half a step of the ramp's end
    for (std::size_t next = reached.size();
         next < o.offsets_m.size() && s.ground_amount_m() >= o.offsets_m[next] - 2.0 * s.soil.dt_s() * fault.offset.velocity_mps; ++next) {
      reached.push_back(p);
      beam::write_pipe_profile(profile_path(o, dip, o.offsets_m[next]), s.pipe());
    }
    checkpoints.observe(s);
  };
  const auto every = std::max<std::size_t>(1, static_cast<std::size_t>(0.002 / sim.soil.dt_s()));
  // the bed let come to rest around the pipe first, at most until --settle-max (examples/common/bedding.hpp)
  examples::bed_in(sim, o.settle_s, observe, every, o.out + "/" + tag + "_bedded_packing.txt", packing.lo_m, packing.hi_m);
  sim.run_until(sim.ground().duration_s() + 1e-9, observe, every, true);
  std::map<double, Peaks> out;
  if (checkpoints.save_if_stopped(sim)) {
    series.write();
    return {out, checkpoints.exit_code()};
  }
  checkpoints.close();  // the end's observation: not replayed by a resumed run
  observe(sim);
  std::printf("\ndip %.0f deg: %zu steps, %zu pair-list rebuilds\n", dip, sim.soil.step_count(), sim.soil.rebuild_count());
  series.write();
  frames.last(sim);
  for (std::size_t k = 0; k < reached.size(); ++k) out[o.offsets_m[k]] = reached[k];
  return {out};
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
      if (key == "--dip") {
        const auto v = args.value();
        o.dips = v == "both" ? std::vector<double>{61.0, 45.0} : args.numbers(v);
      } else if (key == "--length") o.length_m = args.number();
      else if (key == "--width") o.width_m = args.number();
      else if (key == "--height") o.height_m = args.number();
      else if (key == "--burial") o.burial_m = args.number();
      else if (key == "--offsets") o.offsets_m = args.numbers();
      else if (key == "--d-min") o.d_min_m = args.number();
      else if (key == "--d-max") o.d_max_m = args.number();
      else if (key == "--grain-density") o.grain_density = args.number();
      else if (key == "--rolling") o.rolling = args.number();
      else if (key == "--step-fraction") o.step_fraction = args.number();
      else if (key == "--settle") o.settle_s = args.number();
      else if (key == "--settle-max") o.settle_max_s = args.number();
      else if (key == "--beam-every") o.beam_every = args.beam_every();
      else if (key == "--packing") o.packing = args.value();
      else if (key == "--out") o.out = args.value();
      else if (key == "--threads") args.threads();
      else if (key == "--check") o.check = true;
      else if (key == "--check-error") o.check_error = true;
      else if (key == "--dry-run") o.dry_run = true;
      else if (key == "--report") o.report = true;
      else if (key == "--full") {
        o.length_m = 12.0, o.width_m = 0.8, o.height_m = 2.0, o.burial_m = 1.0, o.offsets_m = {0.2, 0.4};
        o.d_min_m = 0.02, o.d_max_m = 0.06;  // table 1's 2-6 cm
      } else if (o.checkpoints.read(args)) continue;
      else
        throw input_error("option", key, "--dip, --length, --width, --height, --burial, --offsets, --d-min, --d-max, --grain-density, "
                                         "--rolling, --step-fraction, --settle, --settle-max, --beam-every, --packing, --out, --threads, --check, --check-error, --dry-run, --report, --full, "
                                         "--checkpoint-every, --resume");
    }
    for (double d : o.dips)
      if (!(d > 0.0 && d <= 90.0)) throw input_error("--dip", d, "(0, 90] deg");
    if (o.offsets_m.empty()) throw input_error("--offsets", "empty", "a list of offsets in m");
    o.checkpoints.check_packing(o.packing);
    if (o.report && (o.check_error || !o.checkpoints.resume.empty()))
      throw input_error("--report", o.check_error ? "with --check-error" : "with --resume", "alone: it runs nothing, it reads the profiles in --out");
    if (!o.checkpoints.resume.empty() && !o.checkpoints.resumes_pour() && o.dips.size() != 1)
      throw input_error("--resume", o.checkpoints.resume, "one dip (--dip 61 or --dip 45): a checkpoint is of one dip's run");
    if (!o.checkpoints.resume.empty() && !o.checkpoints.resumes_pour() && o.check_error)
      throw input_error("--check-error", "with --resume", "a run from the start (the finer run compares every offset)");
    std::sort(o.offsets_m.begin(), o.offsets_m.end());
    check::in_range("--step-fraction", o.step_fraction, 1e-3, 0.9, "[0.001, 0.9] of the stable limit");
    check::positive("--offsets", o.offsets_m.front());
    check::non_negative("--settle", o.settle_s);
    if (o.settle_max_s == 0.0) o.settle_max_s = o.settle_s;
    if (!(o.settle_max_s >= o.settle_s && std::isfinite(o.settle_max_s)))
      throw input_error("--settle-max", o.settle_max_s, ">= --settle (" + std::to_string(o.settle_s) + " s) and finite, or 0 (= --settle: a fixed start)");
    if (!(o.burial_m > 0.5 * pipe_do && o.burial_m < o.height_m - 0.5 * pipe_do - 2 * o.d_max_m))
      throw input_error("--burial", o.burial_m, "between the pipe radius and the ground height less the pipe radius and two grains");
    std::filesystem::create_directories(o.out);
    const Law law = paper_law();
    std::printf("reverse_fault (paper 000): ground %.2f x %.2f x %.2f m, grains %.0f-%.0f mm of %.0f kg/m^3 (kn %.3g N/m, kt %.3g N/m, "
                "cn %.3g N s/m, ct %.3g N s/m, mu %.2g), pipe %.4f/%.4f m in %d elements at depth %.2f m, hanging wall up the dip at 1 m/s "
                "to %.2f m\n",
                o.length_m, o.width_m, o.height_m, 1e3 * o.d_min_m, 1e3 * o.d_max_m, o.grain_density, law.normal_stiffness_npm,
                law.tangential_stiffness_npm, law.normal_damping_nspm, law.tangential_damping_nspm, law.friction_coefficient, pipe_do, pipe_di,
                pipe_elements(o.length_m), o.burial_m, o.offsets_m.back());
    if (o.dry_run) return 0;
    std::map<double, std::map<double, Peaks>> result;
    dem::Packing packing;
    std::optional<coupling::PipeStart> pipe_start;
    if (o.report) {
      std::printf("the key numbers of earlier runs, from their profiles in %s\n", o.out.c_str());
      for (double dip : o.dips)
        for (double off : o.offsets_m) result[dip][off] = profile_peaks(profile_path(o, dip, off));
    } else {
      packing = o.packing.empty() ? build_packing(o) : dem::load_packing(o.packing);
      // the pipe as the packing's bed left it (a packing from before 2026-12-25 has none: straight)
      const std::string shape_file = coupling::pipe_start_path(o.packing.empty() ? o.out + "/packing.txt" : o.packing);
      pipe_start = coupling::load_pipe_start(shape_file, pipe_elements(o.length_m) + 1, packing.particles.size());
      if (pipe_start)
        std::printf("the pipe starts bent as the bed left it (%s: largest displacement %.3g m, %zu pipe contact springs), the grains with %zu "
                    "contact springs\n",
                    shape_file.c_str(), pipe_start->displacements.cwiseAbs().maxCoeff(), pipe_start->contact_springs.size(),
                    packing.springs.pairs.size() + packing.springs.walls.size());
      else
        std::printf("the pipe starts straight (no %s), the grains with %zu contact springs\n", shape_file.c_str(),
                    packing.springs.pairs.size() + packing.springs.walls.size());
      for (double dip : o.dips) {
        auto r = run_dip(o, packing, pipe_start, dip);
        if (r.exit_code != 0) return r.exit_code;
        result[dip] = std::move(r.by_offset);
      }
    }

    std::printf("\n%-6s %-9s %14s %10s %12s %10s\n", "dip", "offset m", "compression", "at x m", "tension", "at x m");
    for (const auto& [dip, by_offset] : result)
      for (const auto& [off, p] : by_offset)
        std::printf("%-6.0f %-9.2f %14.3e %10.2f %12.3e %10.2f\n", dip, off, p.compression, p.compression_x, p.tension, p.tension_x);
    std::printf("paper 000 (fig. 2b, no table): compression grows with offset, is larger at 45 than at 61 deg, and lies on the foot wall "
                "(x < %.2f m here)\n", 0.5 * o.length_m);
    bool ok = true;
    if (result.count(45.0) && result.count(61.0) && !result[45.0].empty() && !result[61.0].empty()) {
      const double c45 = result[45.0].rbegin()->second.compression, c61 = result[61.0].rbegin()->second.compression;
      std::printf("peak compression 45 / 61 deg at %.2f m: %.3f (paper: > 1)\n", o.offsets_m.back(), c45 / c61);
      ok = ok && c45 < 1.1 * c61;  // both negative: 45 deg at least 10 % more compressive
      for (const auto& [dip, by] : result) ok = ok && by.rbegin()->second.compression_x < 0.5 * o.length_m;
    }
    // the key figure: crown strain along the pipe for each dip at the largest offset
    std::ostringstream plot;
    plot << "set terminal pngcairo size 1100,600\nset output 'reverse_fault.png'\nset datafile separator ','\n"
         << "set title 'paper 000: crown strain along the pipe at " << o.offsets_m.back() << " m offset'\n"
         << "set xlabel 'x [m] (fault at " << 0.5 * o.length_m << " m; foot wall left)'\nset ylabel 'crown strain'\nset grid\nplot ";
    bool first = true;
    for (double dip : o.dips) {
      // gnuplot runs in --out: the profile's file name alone
      plot << (first ? "" : ", ") << "'" << std::filesystem::path(profile_path(o, dip, o.offsets_m.back())).filename().string()
           << "' using 3:10 with lines lw 2 title 'dip " << dip << " deg'";
      first = false;
    }
    plot << "\n";
    if (!io::run_gnuplot(o.out + "/reverse_fault.plt", plot.str())) std::printf("(no PNG: gnuplot is missing or failed on reverse_fault.plt, left for later)\n");
    std::printf("wall time %.0f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (o.check_error) {
      // the same packing at half the step with the pipe every step (bench/coupled_accuracy.sh's finest)
      Options fine = o;
      fine.step_fraction = 0.5 * o.step_fraction;
      fine.beam_every = 1;
      fine.out = o.out + "/check_error";
      std::filesystem::create_directories(fine.out);
      std::vector<examples::ErrorRow> rows;
      for (double dip : o.dips) {
        const auto fine_run = run_dip(fine, packing, pipe_start, dip);
        if (fine_run.exit_code != 0) return fine_run.exit_code;
        const auto& finer = fine_run.by_offset;
        for (const auto& [off, p] : result[dip]) {
          const auto& q = finer.at(off);
          char name[96];
          std::snprintf(name, sizeof name, "dip %.0f, offset %.2f m: peak compression", dip, off);
          rows.push_back({name, p.compression, q.compression});
          std::snprintf(name, sizeof name, "dip %.0f, offset %.2f m: peak tension", dip, off);
          rows.push_back({name, p.tension, q.tension});
        }
      }
      char what[96];
      std::snprintf(what, sizeof what, "%.3g of the stable limit, the pipe every step", fine.step_fraction);
      examples::print_error_estimate(rows, what);
    }
    if (o.check && !ok) {
      std::fprintf(stderr, "check failed: the 45 deg fault must compress the pipe at least 10 %% more than the 61 deg one, on the foot wall\n");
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
