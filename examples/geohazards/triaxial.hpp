#pragma once
// The geohazards example's DEM soil in drained triaxial compression (`geohazards --triaxial`): the
// peak strength at a few confining pressures, fitted to Mohr-Coulomb's c and phi and printed
// beside paper 003's silty sand (c 1210 Pa, phi 34.6 deg), so that the bond strength and the
// rolling resistance can be judged against the paper's soil instead of guessed. Paper 004
// calibrated the same contact law this way (its table 2: phi_peak 45 deg at 25 kPa for the
// microparameters of its table 3 in a packing of porosity 0.41), which checks the test itself.
//
// The sample: a prism B x B x 2B poured as the sandbox's ground is (scene.hpp, pour), in a cell of
// six smooth planes and no gravity. The side walls are pistons: each carries the confining
// pressure over its current area against the grains' load on it (Soil::wall_load_n), with the
// mass of a layer of grains and Cundall's local damping, so it follows the sample as fast as the
// sample moves (a servo wall driven by the stress error alone would need a gain far below what
// a strain rate of 0.2/s asks at kPa pressures). First every wall but the floor consolidates
// the sample to the pressure; the bonds are made there (as the sandbox bonds its settled ground);
// then the lid moves down at the strain rate and the floor stays.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "scene.hpp"

namespace geohazards {

/// One test's key numbers: at the peak of the deviator stress q = sigma_1 - sigma_3 (each
/// averaged over 0.25 % of axial strain).
struct TriaxialTest {
  double confining_pa = 0, sigma1_pa = 0, sigma3_pa = 0, peak_strain = 0, peak_phi_deg = 0, end_phi_deg = 0, porosity = 0;
  std::size_t grains = 0, bonds_at_start = 0, bonds_at_end = 0;
};

/// The friction angle that the stresses mobilise with no cohesion: sin(phi) = (s1 - s3) / (s1 + s3).
inline double mobilised_phi_deg(double s1, double s3) { return std::asin(std::clamp((s1 - s3) / (s1 + s3), -1.0, 1.0)) * 180.0 / pi; }

/// The first line of a triaxial run's checkpoint (<out>/checkpoint.bin).
inline constexpr const char* triaxial_checkpoint_kind = "geohazards-triaxial-checkpoint 1";

/// Where a triaxial run stands between two steps: the tests done, and the present test's phase and
/// loop state. A checkpoint holds it beside the test's soil, its curve and its frames' list, so that
/// a run stopped in any test goes on bit for bit (the sample is poured again: the pour is the same).
struct TriaxialProgress {
  std::vector<TriaxialTest> done;
  bool compressing = false;            ///< false: consolidating
  std::array<double, 6> inward_mps{};  ///< the pistons' speeds into the cell
  double t_start = 0, next_checkpoint_s = 0;
  bool consolidated = false;
  TriaxialTest test;                   ///< the present test's numbers so far
  double h0 = 0, v0 = 0, from = 0, s1_sum = 0, s3_sum = 0, peak_q = -1e300, next_frame = 0.025;
  std::size_t n = 0, points = 0;
  template <class Archive>
  void state(Archive& ar) {
    ar(done, compressing, inward_mps, t_start, next_checkpoint_s, consolidated, test, h0, v0, from, s1_sum, s3_sum, peak_q, next_frame, n,
       points);
  }
};

/// The next test (confining pressure o.confining_pa[g.done.size()]) on the sample (its grains, and
/// the cell [lo, hi]), from its start or, with `resume`, from o.checkpoints.resume; its curve
/// appended to `curve`, its result to g.done. Checkpoints every --checkpoint-every seconds of the
/// test's simulated time, and when a stop signal arrives (then throws examples::Stopped).
inline void triaxial_next(const Options& o, const dem::ParticleSet& sample, const Vec3& lo, const Vec3& hi, io::CsvTable& curve,
                          TriaxialProgress& g, bool resume) {
  Soil soil = make_soil(o);
  soil.particles = sample;
  soil.gravity_mps2 = Vec3::Zero();  // the cell's pressure only
  soil.time_step.recommended_fraction = o.dt_fraction;
  soil.keep_wall_loads = true;
  // x low, x high, y low, y high, z low (the floor), z high (the lid): planes, smooth (the wall law)
  soil.walls.clear();
  for (int k = 0; k < 6; ++k) {
    Vec3 n = Vec3::Zero();
    n[k / 2] = k % 2 ? -1.0 : 1.0;
    soil.walls.push_back(walls::Wall::plane(k % 2 ? hi : lo, n));
  }
  constexpr int base = 4, lid = 5;
  const std::string path = o.out + "/checkpoint.bin";
  std::optional<io::VtkSeries> frames;
  auto frames_of = [&](double p3) { frames.emplace(o.out, "triaxial_" + std::to_string(static_cast<int>(std::lround(p3))) + "pa"); };
  double p3_pa = 0;
  if (resume) {
    dem::load_checkpoint(soil, o.checkpoints.resume, [&](io::StateReader& r) {
      r(g);
      if (g.done.size() >= o.confining_pa.size()) throw input_error("--resume", o.checkpoints.resume, "a checkpoint of a test these --confining pressures still run");
      p3_pa = o.confining_pa[g.done.size()];
      frames_of(p3_pa);
      r(curve, *frames);
    }, triaxial_checkpoint_kind);
    std::printf("resumed from %s in the test at %.0f Pa, t = %.6g s\n", o.checkpoints.resume.c_str(), p3_pa, soil.time_s());
  } else {
    soil.prepare();
    std::vector<TriaxialTest> done = std::move(g.done);
    g = TriaxialProgress{};
    g.done = std::move(done);
    p3_pa = o.confining_pa[g.done.size()];
    frames_of(p3_pa);
    g.t_start = soil.time_s();
    g.next_checkpoint_s = g.t_start + o.checkpoints.every_s;
  }
  const double dt = soil.dt_s();
  auto save = [&] { dem::save_checkpoint(soil, path, [&](io::StateWriter& w) { w(g, curve, *frames); }, triaxial_checkpoint_kind); };
  // between two steps, where the loop's state is whole: a checkpoint at the interval or at a stop signal
  auto checkpoint = [&](const char* phase) {
    if (o.checkpoints.every_s > 0 && soil.time_s() >= g.next_checkpoint_s) {
      save();
      g.next_checkpoint_s += o.checkpoints.every_s;
    }
    if (io::stop_signal()) {
      save();
      throw examples::Stopped(io::stop_signal(), phase, path);
    }
  };
  auto extent = [&](int axis) { return soil.walls[2 * axis + 1].point_m[axis] - soil.walls[2 * axis].point_m[axis]; };
  auto area = [&](int k) { return extent((k / 2 + 1) % 3) * extent((k / 2 + 2) % 3); };
  auto pressure = [&](int k) { return -soil.wall_load_n(static_cast<std::size_t>(k)).dot(soil.walls[k].normal) / area(k); };
  auto piston = [&](int k) {  // the wall under p3 against the grains, its speed along its normal into the cell
    const double mass = bulk_density * area(k) * o.d_max_m;
    double f = (p3_pa - pressure(k)) * area(k);
    f -= 0.7 * std::abs(f) * (g.inward_mps[k] > 0 ? 1.0 : g.inward_mps[k] < 0 ? -1.0 : 0.0);
    g.inward_mps[k] += dt * f / mass;
    soil.walls[k].velocity_mps = g.inward_mps[k] * soil.walls[k].normal;
  };
  auto lateral = [&] { return 0.25 * (pressure(0) + pressure(1) + pressure(2) + pressure(3)); };
  auto volume = [&] { return extent(0) * extent(1) * extent(2); };
  auto cell_porosity = [&] {
    const auto& w = soil.walls;
    return dem::porosity(soil.particles, Vec3(w[0].point_m.x(), w[2].point_m.y(), w[4].point_m.z()),
                         Vec3(w[1].point_m.x(), w[3].point_m.y(), w[5].point_m.z()));
  };
  auto bonds = [&] {
    std::size_t b = 0;
    for (const auto& h : soil.particle_contacts().history) b += h.bond.bonded;
    return b;
  };

  if (!g.compressing) {
    // consolidation: every wall but the floor a piston, until each reads p3 within 1 % and the grains are at rest
    for (;;) {
      checkpoint("in the triaxial test's consolidation");
      for (const int k : {0, 1, 2, 3, lid}) piston(k);
      soil.step();
      if (soil.time_s() - g.t_start < 0.05 || soil.step_count() % 100 != 0) continue;
      bool at_pressure = true;
      for (int k = 0; k < 6; ++k) at_pressure = at_pressure && std::abs(pressure(k) - p3_pa) < 0.01 * p3_pa;
      const double kinetic = soil.particles.kinetic_energy_j(), scale = p3_pa * volume() * 1e-6;  // against the work p V 1e-6
      g.consolidated = at_pressure && kinetic < scale;
      if (g.consolidated || soil.time_s() - g.t_start > 2.0) break;
    }
    if (o.bond_strength_pa > 0) soil.bond_contacts();
    g.test = TriaxialTest{.confining_pa = p3_pa, .porosity = cell_porosity(), .grains = soil.particles.size(), .bonds_at_start = bonds()};
    std::printf("  p3 %.0f Pa: consolidated in %.3f s%s, porosity %.3f, %zu bonds\n", p3_pa, soil.time_s() - g.t_start,
                g.consolidated ? "" : " (not every wall within 1 % of the pressure, or not at rest: stopped at 2 s)", g.test.porosity,
                g.test.bonds_at_start);
    // compression: the lid down at the strain rate, the floor still, the side walls pistons
    g.h0 = extent(2), g.v0 = volume();
    soil.walls[base].velocity_mps.setZero();
    soil.walls[lid].velocity_mps = Vec3(0, 0, -o.strain_rate_ps * g.h0);
    frames->write(soil.particles, soil.time_s());
    g.compressing = true;
  }
  // the loads jump from step to step as force chains form and buckle: each point is the mean over 0.25 % of strain
  const double interval = 0.0025;
  TriaxialTest& t = g.test;
  while (g.from < o.axial_strain - 1e-12) {
    checkpoint("in the triaxial test's compression");
    for (const int k : {0, 1, 2, 3}) piston(k);
    soil.step();
    const double strain = 1.0 - extent(2) / g.h0;
    g.s1_sum += 0.5 * (pressure(base) + pressure(lid)), g.s3_sum += lateral(), ++g.n;
    if (strain < g.from + interval) continue;
    const double s1 = g.s1_sum / g.n, s3 = g.s3_sum / g.n, phi = mobilised_phi_deg(s1, s3);
    curve.add({p3_pa, g.from + 0.5 * interval, s1, s3, 1.0 - volume() / g.v0, phi});
    if (s1 - s3 > g.peak_q) g.peak_q = s1 - s3, t.sigma1_pa = s1, t.sigma3_pa = s3, t.peak_strain = g.from + 0.5 * interval, t.peak_phi_deg = phi;
    t.end_phi_deg = phi;
    g.from += interval, g.s1_sum = g.s3_sum = 0, g.n = 0;
    if (++g.points % 4 == 0) {
      std::printf("\r  p3 %.0f Pa: axial strain %4.1f %%, sigma_1 %7.0f Pa, sigma_3 %7.0f Pa, phi %4.1f deg (peak %4.1f at %4.1f %%)   ", p3_pa,
                  100 * strain, s1, s3, phi, t.peak_phi_deg, 100 * t.peak_strain);
      std::fflush(stdout);
    }
    if (strain >= g.next_frame) frames->write(soil.particles, soil.time_s()), g.next_frame += 0.025;
  }
  frames->write(soil.particles, soil.time_s());
  t.bonds_at_end = bonds();
  std::printf("\n");
  g.done.push_back(t);
}

/// Mohr-Coulomb through the tests' peaks: (s1 - s3) / 2 = c cos(phi) + (s1 + s3) / 2 sin(phi) by
/// least squares, {c [Pa], phi [deg]}; one test gives phi with c = 0.
inline std::pair<double, double> mohr_coulomb_fit(const std::vector<TriaxialTest>& tests) {
  if (tests.size() == 1) return {0.0, mobilised_phi_deg(tests[0].sigma1_pa, tests[0].sigma3_pa)};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(tests.size());
  for (const auto& t : tests) {
    const double s = 0.5 * (t.sigma1_pa + t.sigma3_pa), q = 0.5 * (t.sigma1_pa - t.sigma3_pa);
    sx += s, sy += q, sxx += s * s, sxy += s * q;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), intercept = (sy - slope * sx) / n;
  const double phi = std::asin(std::clamp(slope, -1.0, 1.0));
  return {intercept / std::cos(phi), phi * 180.0 / pi};
}

/// The numbers to 6 digits, `separator` between them.
inline std::string joined(const std::vector<double>& v, const char* separator) {
  std::ostringstream s;
  for (std::size_t k = 0; k < v.size(); ++k) s << (k ? separator : "") << v[k];
  return s.str();
}

/// The tests of the options and their fit beside paper 003's soil; CSV, VTK and a PNG. With
/// --check, 2 unless the peak deviator grows by at least 10 % from the lowest to the highest
/// pressure and every peak friction angle lies between 15 and 75 deg.
inline int triaxial(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const double b = o.sample_width_m;
  std::printf("triaxial compression of paper 003's sandbox soil: sample %.2f x %.2f x %.2f m, grains %.0f-%.0f mm (Cundall-Strack E %.0f MPa, "
              "phi_micro %.0f deg, rolling), bonds %.0f Pa, confining %s Pa, strain rate %.2f /s to %.0f %%\n",
              b, b, 2 * b, 1e3 * o.d_min_m, 1e3 * o.d_max_m, o.grain_modulus_pa / 1e6, phi_micro, o.bond_strength_pa,
              joined(o.confining_pa, ", ").c_str(), o.strain_rate_ps, 100 * o.axial_strain);
  const Vec3 lo(0, -0.5 * b, 0), hi(b, 0.5 * b, 2 * b);
  Soil poured = make_soil(o);
  pour(poured, o, lo, hi).done();  // no more use for the pour's checkpoint: a test's checkpoint pours the sample again (the same bits)
  const double coordination = dem::coordination_number(poured);
  auto& p = poured.particles;
  p.erase_if([&](index_t i) { return p.position_m(2, i) > hi.z(); });
  double top = 0;
  for (index_t i = 0; i < p.size(); ++i) top = std::max(top, p.position_m(2, i) + p.radius_m[static_cast<Eigen::Index>(i)]);
  const double n = dem::porosity(p, Vec3(lo.x(), lo.y(), 0.01), Vec3(hi.x(), hi.y(), hi.z() - o.d_max_m));
  const double grain_density = to_bulk_density(p, n);
  std::printf("  %zu grains, porosity %.3f as poured, coordination %.2f, grain density %.0f kg/m^3 for a bulk density of %.0f\n", p.size(), n,
              coordination, grain_density, bulk_density);
  io::CsvTable curve(o.out + "/triaxial.csv", {"confining_pa", "axial_strain", "sigma1_pa", "sigma3_pa", "volumetric_strain", "phi_mobilised_deg"});
  TriaxialProgress g;
  bool resume = !o.checkpoints.resume.empty() && !o.checkpoints.resumes_pour();  // a pour's checkpoint is the pour's, above
  if (resume && io::checkpoint_kind(o.checkpoints.resume) != triaxial_checkpoint_kind)
    throw input_error("--resume", o.checkpoints.resume, "a checkpoint of --triaxial (its first line: geohazards-triaxial-checkpoint 1)");
  while (g.done.size() < o.confining_pa.size()) {
    triaxial_next(o, p, lo, Vec3(hi.x(), hi.y(), top), curve, g, resume);
    resume = false;
    curve.write();
  }
  const std::vector<TriaxialTest>& tests = g.done;
  io::CsvTable peaks(o.out + "/triaxial_peaks.csv", {"confining_pa", "sigma1_pa", "sigma3_pa", "peak_axial_strain", "peak_phi_deg", "end_phi_deg"});
  std::printf("\n%-14s %7s %9s %11s %11s %10s %10s %9s %14s\n", "confining, Pa", "grains", "porosity", "sigma_1, Pa", "sigma_3, Pa", "at strain",
              "peak phi", "end phi", "bonds start/end");
  for (const auto& t : tests) {
    std::printf("%-14.0f %7zu %9.3f %11.0f %11.0f %9.1f%% %10.1f %9.1f %8zu/%zu\n", t.confining_pa, t.grains, t.porosity, t.sigma1_pa, t.sigma3_pa,
                100 * t.peak_strain, t.peak_phi_deg, t.end_phi_deg, t.bonds_at_start, t.bonds_at_end);
    peaks.add({t.confining_pa, t.sigma1_pa, t.sigma3_pa, t.peak_strain, t.peak_phi_deg, t.end_phi_deg});
  }
  peaks.write();
  const auto [c, phi] = mohr_coulomb_fit(tests);
  std::printf("\n%-44s %10s %10s %8s\n", "peak strength (Mohr-Coulomb)", "pipedem", "paper 003", "diff %");
  std::printf("%-44s %10.0f %10.0f %8.1f\n", tests.size() > 1 ? "cohesion c, Pa" : "cohesion c, Pa (one test: taken as 0)", c, cohesion_pa,
              100.0 * (c - cohesion_pa) / cohesion_pa);
  std::printf("%-44s %10.1f %10.1f %8.1f\n", "friction angle phi, deg", phi, phi_soil, 100.0 * (phi - phi_soil) / phi_soil);
  std::printf("(paper 004's calibration of these microparameters, dense (porosity 0.41) at 25 kPa: phi_peak 45 deg)\n");
  const std::string plot =
      "set terminal pngcairo size 1100,500 noenhanced\nset output 'triaxial.png'\nset datafile separator ','\nset multiplot layout 1,2\n"
      "set title 'triaxial compression of the DEM soil'\nset key bottom right\n"
      // the silty sand's peak at each pressure: sigma_1 = N sigma_3 + 2 c sqrt(N), N = tan^2(45 + phi / 2)
      "Nphi = tan(pi / 4 + 34.6 * pi / 360)**2\nK = 2 * 1210 * sqrt(Nphi)\nset xlabel 'axial strain [%]'\nset ylabel 'mobilised friction angle [deg]'\nset grid\n"
      "plot for [p in '" + joined(o.confining_pa, " ") + "'] 'triaxial.csv' using ($1 == p + 0 ? 100 * $2 : 1/0):6 with lines lw 2 "
      "title sprintf('%.0f Pa', p + 0), for [p in '" + joined(o.confining_pa, " ") + "'] asin((Nphi * p + K - p) / (Nphi * p + K + p)) * 180 / pi "
      "with lines dt 2 lw 2 title sprintf('paper 003 (c 1210 Pa, phi 34.6 deg) at %.0f Pa', p + 0)\n"
      "set title 'volume change (contraction positive)'\nset key top right\nset ylabel 'volumetric strain [%]'\n"
      "plot for [p in '" + joined(o.confining_pa, " ") + "'] 'triaxial.csv' using ($1 == p + 0 ? 100 * $2 : 1/0):(100 * $5) with lines lw 2 "
      "title sprintf('%.0f Pa', p + 0)\nunset multiplot\n";
  if (!io::run_gnuplot(o.out + "/triaxial.plt", plot)) std::printf("(no PNG: gnuplot is missing or failed on triaxial.plt, left for later)\n");
  std::printf("wall time %.0f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (o.check) {
    const auto [lowest, highest] = std::minmax_element(tests.begin(), tests.end(), [](const auto& a, const auto& b) {
      return a.confining_pa < b.confining_pa;
    });
    const double q_low = lowest->sigma1_pa - lowest->sigma3_pa, q_high = highest->sigma1_pa - highest->sigma3_pa;
    bool ok = tests.size() < 2 || q_high > 1.1 * q_low;
    for (const auto& t : tests) ok = ok && t.peak_phi_deg > 15.0 && t.peak_phi_deg < 75.0;
    if (!ok) {
      std::fprintf(stderr, "check failed: peak deviator %.4g Pa at %.4g Pa, %.4g Pa at %.4g Pa; peak phi %.3g deg at the lowest\n", q_high,
                   highest->confining_pa, q_low, lowest->confining_pa, lowest->peak_phi_deg);
      return 2;
    }
  }
  return 0;
}

}  // namespace geohazards
