// The soil-spring baseline of papers 002 and 003: an elastic pipe on ALA (2001) springs to the
// free-field ground movement, solved by incremental static Newton-Raphson with corotational
// kinematics (the axial force bends the pipe, paper 002 sec. 3.5.2).
//
//   soil_springs [--paper 002|003|all] [--elements-002 280] [--elements-003 150] [--increments 60]
//                [--porosity-002 0.49] [--small-displacement] [--hyperbolic] [--threads N] [--out out/soil_springs]
//
// Paper 002: HDPE pipe (D 0.125 m, t 0.0114 m, E 1 GPa) 14 m long, ends fixed to the box walls,
// vertical dislocation and 45 deg reverse and normal faults at burial 0.3 / 0.6 / 0.9 m, offset
// 0.30 m. Paper 003: UPVC pipe 1.5 m, ends held in translation to their box segment, uplift of the
// right 500 mm to 100 mm, settlement 25 and 50 mm over the central 500 mm, landslide 100 mm.
// Writes one profile CSV per case, summary CSVs and PNG plots; prints the peaks beside the paper's.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <pipedem/beam.hpp>
#include <pipedem/ground.hpp>
#include <pipedem/io.hpp>
#include <pipedem/simulator.hpp>
#include <pipedem/soil.hpp>

#include "../common/cli.hpp"

namespace {
using namespace pipedem;
using namespace pipedem::beam;

struct Options {
  std::string paper = "all", out = "out/soil_springs";
  int elements_002 = 280, elements_003 = 150, increments = 60;
  double porosity_002 = 0.49;
  bool small_displacement = false;
  bool hyperbolic = false;  ///< the springs' hyperbolic variant (soil::HyperbolicSprings), same stiffness and capacity
};

using Corot = Pipe<EulerBernoulli, LinearElastic, Corotational, Static>;
using Small = Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Static>;

/// The final profile of one case and the pipe's largest rise above its ground.
struct CaseResult {
  std::vector<ProfilePoint> profile;
  double relative_uplift_m = 0.0;  ///< max over the nodes of (pipe - ground) upwards, at the end
};

/// Runs one case and returns its result (and writes the profile).
template <class P, class SpringsT, class Ground>
CaseResult run_case(const SpringsT& springs, const Model& m, const LinearElastic& mat, const Ground& g, PipeEnds ends,
                    int increments, const std::filesystem::path& csv) {
  Simulator<SpringsT, P, Ground> sim(springs, m, mat, g, ends);
  sim.run(g.duration_s() / increments);
  write_pipe_profile(csv, sim.pipe());
  CaseResult r{pipe_profile(sim.pipe())};
  for (const auto& n : sim.springs().states()) r.relative_uplift_m = std::max(r.relative_uplift_m, n.relative_m[2]);
  return r;
}

template <class Ground>
CaseResult run_either(const Options& o, const soil::Springs& springs, const Model& m, const LinearElastic& mat,
                      const Ground& g, PipeEnds ends, const std::filesystem::path& csv) {
  if (o.hyperbolic) {
    const soil::HyperbolicSprings h{springs.per_length};
    return o.small_displacement ? run_case<Small>(h, m, mat, g, ends, o.increments, csv)
                                : run_case<Corot>(h, m, mat, g, ends, o.increments, csv);
  }
  return o.small_displacement ? run_case<Small>(springs, m, mat, g, ends, o.increments, csv)
                              : run_case<Corot>(springs, m, mat, g, ends, o.increments, csv);
}

struct Peak {
  double value = 0.0, x_m = 0.0;
};
template <class F>
Peak peak_abs(const std::vector<ProfilePoint>& p, F field, double x_lo, double x_hi) {
  Peak best;
  for (const auto& pt : p)
    if (pt.x_m >= x_lo && pt.x_m <= x_hi && std::abs(field(pt)) > std::abs(best.value)) best = {field(pt), pt.x_m};
  return best;
}

void paper002(const Options& o) {
  const double length = 14.0, x_fault = 7.0, surface_z = 1.0, offset = 0.30, rate = 0.5;
  const double pipe_d = 0.125, pipe_t = 0.0114;  // paper 002 table 2 [m]
  const auto section = AnnularSection::from_diameters(pipe_d, pipe_d - 2 * pipe_t);
  const LinearElastic hdpe{1.0e9, 0.46, 950.0};  // density not given in paper 002 (REFERENCES.md)
  const double gamma = 2400.0 * (1.0 - o.porosity_002) * 9.81;  // bulk unit weight of the DEM ground
  std::printf("paper 002 baseline: HDPE D 0.125 m t 0.0114 m E 1 GPa, %d elements over 14 m, ALA springs "
              "(phi 35 deg, f 0.6, gamma %.0f N/m^3 from 2400 kg/m^3 at porosity %.2f), offset 0.30 m, %s kinematics, %s springs\n",
              o.elements_002, gamma, o.porosity_002, o.small_displacement ? "small-displacement" : "corotational",
              o.hyperbolic ? "hyperbolic (Kondner)" : "elastic-perfectly plastic");
  io::CsvTable summary(o.out + "/paper002_summary.csv",
                       {"case", "burial_m", "fault", "max_moment_nm", "x_max_moment_m", "min_moment_nm", "x_min_moment_m",
                        "max_axial_force_n", "min_axial_force_n", "max_uplift_m", "max_rise_above_ground_m", "cover_m"});
  std::printf("%-5s %-9s %5s %11s %7s %11s %7s %11s %11s %9s %9s %8s\n", "case", "fault", "H m", "M+ N m", "at m", "M- N m", "at m",
              "N max N", "N min N", "uz max m", "rise m", "cover m");
  struct Row {
    double m_plus, x_plus, m_minus, x_minus, n_max, n_min;
    bool out_of_ground;  ///< the pipe's crown rose above the ground surface somewhere
  };
  std::vector<Row> rows;  // [depth][fault]
  const char* names[3] = {"vertical", "reverse", "normal"};
  for (int depth = 1; depth <= 3; ++depth) {
    const double h = 0.3 * depth, z = surface_z - h;
    auto m = Model::straight(Vec3(0, 0, z), Vec3(length, 0, z), o.elements_002, section, hdpe);
    const auto springs = soil::Springs::ala({pipe_d, h, gamma, 35.0});
    for (int fault = 1; fault <= 3; ++fault) {
      const int id = 100 + 10 * depth + fault;
      const auto csv = o.out + "/paper002_case" + std::to_string(id) + ".csv";
      CaseResult res;
      const ground::Ramp ramp{rate, offset};
      if (fault == 1) res = run_either(o, springs, m, hdpe, ground::VerticalDislocation{x_fault, ramp}, {}, csv);
      else
        res = run_either(o, springs, m, hdpe,
                       ground::DipSlip{x_fault, z, 45.0, fault == 2 ? ground::Sense::reverse : ground::Sense::normal, ramp}, {}, csv);
      // ALA's uplift spring resists with Q_u however far the pipe rises; past its cover H - D/2 the
      // crown is above the ground surface, where no spring model of the soil holds
      const double cover = h - 0.5 * pipe_d;
      Row r{-1e300, 0, 1e300, 0, -1e300, 1e300, res.relative_uplift_m > cover};
      double up = 0;
      for (const auto& q : res.profile) {
        if (q.moment_y_nm > r.m_plus) r.m_plus = q.moment_y_nm, r.x_plus = q.x_m;
        if (q.moment_y_nm < r.m_minus) r.m_minus = q.moment_y_nm, r.x_minus = q.x_m;
        r.n_max = std::max(r.n_max, q.axial_force_n);
        r.n_min = std::min(r.n_min, q.axial_force_n);
        up = std::max(up, q.displacement_m.z());
      }
      std::printf("%-5d %-9s %5.1f %11.1f %7.2f %11.1f %7.2f %11.1f %11.1f %9.4f %9.4f %8.4f%s\n", id, names[fault - 1], h, r.m_plus,
                  r.x_plus, r.m_minus, r.x_minus, r.n_max, r.n_min, up, res.relative_uplift_m, cover,
                  r.out_of_ground ? "  out of the ground" : "");
      summary.add({static_cast<double>(id), h, static_cast<double>(fault), r.m_plus, r.x_plus, r.m_minus, r.x_minus, r.n_max, r.n_min, up,
                   res.relative_uplift_m, cover});
      rows.push_back(r);
    }
  }
  summary.write();
  // the directions of REFERENCES.md (found by paper 002's DEM; here checked on the spring baseline)
  auto row = [&](int fault, int depth) { return rows[static_cast<std::size_t>(3 * (depth - 1) + fault - 1)]; };
  auto peak = [&](int fault, int depth) { return std::max(row(fault, depth).m_plus, -row(fault, depth).m_minus); };
  for (int f = 1; f <= 3; ++f) {
    const bool compresses = row(f, 1).n_min < 0 && -row(f, 1).n_min > std::abs(row(f, 1).n_max);
    const bool none = std::max(std::abs(row(f, 1).n_min), std::abs(row(f, 1).n_max)) < 1.0;  // first order: no stretching
    std::printf("  %-8s: %s; peak |M| %.0f / %.0f / %.0f N m at H = 0.3 / 0.6 / 0.9 m (%s with burial); "
                "M+ %.2f m and M- %.2f m from the fault\n",
                names[f - 1], none ? "no axial force" : compresses ? "pipe in compression" : "pipe in tension", peak(f, 1), peak(f, 2), peak(f, 3),
                peak(f, 2) > peak(f, 1) && peak(f, 3) > peak(f, 2) ? "grows" : "does NOT grow monotonically",
                row(f, 2).x_plus - x_fault, row(f, 2).x_minus - x_fault);
    // paper 002 sec. 3.3: vertical and reverse: M > 0 on the fixed side, < 0 on the moving side; normal: the opposite
    bool signs = true;
    for (int d = 1; d <= 3; ++d) signs &= (f == 3) == (row(f, d).x_plus > x_fault) && (f == 3) == (row(f, d).x_minus < x_fault);
    std::printf("            moment signs by side as paper 002 describes: %s\n", signs ? "yes" : "NO");
    for (int d = 1; d <= 3; ++d)
      if (row(f, d).out_of_ground)
        std::printf("            H = %.1f m: the pipe rose out of the ground (ALA's springs do not hold there)\n", 0.3 * d);
  }
  std::string plot = "set terminal pngcairo size 1400,900\nset output 'paper002.png'\nset datafile separator ','\n"
                     "set multiplot layout 2,3 title 'paper 002 baseline on ALA springs: bending moment M_y and axial force N'\n";
  for (int f = 1; f <= 3; ++f) {
    plot += std::string("set title '") + names[f - 1] + " fault: M_y [N m]'\nset xlabel 'x [m]'\nplot ";
    for (int d = 1; d <= 3; ++d)
      plot += "'paper002_case" + std::to_string(100 + 10 * d + f) + ".csv' using 3:8 with lines title 'H = " + std::to_string(0.3 * d).substr(0, 3) + " m'" + (d < 3 ? ", " : "\n");
  }
  for (int f = 1; f <= 3; ++f) {
    plot += std::string("set title '") + names[f - 1] + " fault: N [N]'\nplot ";
    for (int d = 1; d <= 3; ++d)
      plot += "'paper002_case" + std::to_string(100 + 10 * d + f) + ".csv' using 3:7 with lines title 'H = " + std::to_string(0.3 * d).substr(0, 3) + " m'" + (d < 3 ? ", " : "\n");
  }
  plot += "unset multiplot\n";
  if (!io::run_gnuplot(o.out + "/paper002.plt", plot)) std::printf("(no PNG: gnuplot is missing or failed on paper002.plt, left for later)\n");
}

void paper003(const Options& o) {
  // UPVC pipe: paper 003's table 1 is empty in our text; REFERENCES.md: a DN50 pipe (D 50 mm,
  // t 2.4 mm, E 3.0 GPa, 1400 kg/m^3); Poisson's ratio 0.38 (not given; torsion only)
  const auto section = AnnularSection::from_diameters(0.05, 0.05 - 2 * 0.0024);
  const LinearElastic upvc{3.0e9, 0.38, 1400.0};
  const double length = 1.5, gamma = 1631.0 * 9.81, delta_deg = std::atan(0.38) * 180.0 / pi;
  std::printf("paper 003 PSI model: UPVC D 50 mm t 2.4 mm E 3 GPa (REFERENCES.md), %d elements over 1.5 m, ALA springs "
              "(phi 34.6 deg, c 1210 Pa, gamma %.0f N/m^3, interface tan delta 0.38), %s kinematics, %s springs\n",
              o.elements_003, gamma, o.small_displacement ? "small-displacement" : "corotational",
              o.hyperbolic ? "hyperbolic (Kondner)" : "elastic-perfectly plastic");
  auto soil_at = [&](double h) {
    soil::AlaSoil s{0.05, h, gamma, 34.6, 1210.0};
    s.interface_friction_angle_deg = delta_deg;  // paper 003's pipe-soil friction 0.38
    return soil::Springs::ala(s);
  };
  const PipeEnds pinned{PipeEnd::pinned, PipeEnd::pinned};
  io::CsvTable summary(o.out + "/paper003_summary.csv",
                       {"case", "peak_tension_strain", "x_tension_m", "paper_tension_strain", "peak_compression_strain",
                        "x_compression_m", "paper_compression_strain"});
  struct Case {
    std::string name;
    double paper_tension, paper_compression;  // NaN: not given in the text
    std::vector<ProfilePoint> profile;
  };
  std::vector<Case> cases;
  const double h = 0.3, z = -h;
  auto m = Model::straight(Vec3(0, 0, z), Vec3(length, 0, z), o.elements_003, section, upvc);
  cases.push_back({"uplift_100mm", 0.0112, -0.0039,
                   run_either(o, soil_at(h), m, upvc, ground::VerticalDislocation{1.0, {0.1, 0.1}}, pinned, o.out + "/paper003_uplift_100mm.csv").profile});
  cases.push_back({"settlement_25mm", 0.0020, -0.0022,
                   run_either(o, soil_at(h), m, upvc, ground::Settlement{ground::FourierProfile::paper003_25mm(0.75), 0.5, 1.0, 1.0},
                              pinned, o.out + "/paper003_settlement_25mm.csv").profile});
  cases.push_back({"settlement_50mm", 0.0031, -0.0033,
                   run_either(o, soil_at(h), m, upvc, ground::Settlement{ground::FourierProfile::paper003_50mm(0.75), 0.5, 1.0, 1.0},
                              pinned, o.out + "/paper003_settlement_50mm.csv").profile});
  // landslide: burial 70 mm; the zone's width is not given: the central 500 mm (as the settlement)
  auto ml = Model::straight(Vec3(0, 0, -0.07), Vec3(length, 0, -0.07), o.elements_003, section, upvc);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  cases.push_back({"landslide_100mm", nan, nan,
                   run_either(o, soil_at(0.07), ml, upvc, ground::Landslide{0.5, 1.0, {0.1, 0.1}}, pinned,
                              o.out + "/paper003_landslide_100mm.csv").profile});
  std::printf("%-17s %12s %7s %10s %9s %12s %7s %10s %9s\n", "case", "tension", "at m", "paper", "error", "compression", "at m", "paper",
              "error");
  for (auto& c : cases) {
    // crown strain, or for the landslide the springline facing the slide (-y)
    const bool slide = c.name.rfind("landslide", 0) == 0;
    Peak t{-1e300, 0}, k{1e300, 0};
    for (const auto& q : c.profile) {
      const double e = slide ? q.springline_minus_y_strain : q.crown_strain;
      if (e > t.value) t = {e, q.x_m};
      if (e < k.value) k = {e, q.x_m};
    }
    // error of the magnitude: > 0 when the springs give more strain than measured
    auto err = [nan](double ours, double paper) { return std::isnan(paper) ? nan : 100.0 * (std::abs(ours) - std::abs(paper)) / std::abs(paper); };
    std::printf("%-17s %+11.3f%% %7.3f %+9.2f%% %+8.0f%% %+11.3f%% %7.3f %+9.2f%% %+8.0f%%\n", c.name.c_str(), 100 * t.value, t.x_m,
                100 * c.paper_tension, err(t.value, c.paper_tension), 100 * k.value, k.x_m, 100 * c.paper_compression,
                err(k.value, c.paper_compression));
    summary.add({static_cast<double>(&c - cases.data()), t.value, t.x_m, c.paper_tension, k.value, k.x_m, c.paper_compression});
  }
  summary.write();
  std::string plot = "set terminal pngcairo size 1400,900\nset output 'paper003.png'\nset datafile separator ','\n"
                     "set multiplot layout 2,2 title 'paper 003 PSI model on ALA springs: axial strain at the crown (landslide: -y springline)'\n";
  const char* files[4] = {"uplift_100mm", "settlement_25mm", "settlement_50mm", "landslide_100mm"};
  for (int k = 0; k < 4; ++k)
    plot += std::string("set title '") + files[k] + "'\nset xlabel 'x from the left end [m]'\nset ylabel 'strain'\nplot 'paper003_" + files[k] +
            ".csv' using 3:" + (k == 3 ? "13" : "10") + " with lines title 'springs'\n";
  plot += "unset multiplot\n";
  if (!io::run_gnuplot(o.out + "/paper003.plt", plot)) std::printf("(no PNG: gnuplot is missing or failed on paper003.plt, left for later)\n");
}
}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    examples::Arguments args(argc, argv);
    while (args.next()) {
      const std::string& k = args.key();
      if (k == "--paper") o.paper = args.value();
      else if (k == "--out") o.out = args.value();
      else if (k == "--elements-002") o.elements_002 = static_cast<int>(args.whole(8, 1e5, "a whole number of elements in [8, 1e5]"));
      else if (k == "--elements-003") o.elements_003 = static_cast<int>(args.whole(8, 1e5, "a whole number of elements in [8, 1e5]"));
      else if (k == "--increments") o.increments = static_cast<int>(args.whole(1, 1e5, "a whole number in [1, 1e5]"));
      else if (k == "--porosity-002") o.porosity_002 = args.number();
      else if (k == "--small-displacement") o.small_displacement = true;
      else if (k == "--hyperbolic") o.hyperbolic = true;
      else if (k == "--threads") args.threads();
      else
        throw input_error("option", k, "--paper, --out, --elements-002, --elements-003, --increments, --porosity-002, --small-displacement, "
                                       "--hyperbolic, --threads");
    }
    if (o.paper != "002" && o.paper != "003" && o.paper != "all") throw input_error("--paper", o.paper, "002, 003 or all");
    check::in_range("--porosity-002", o.porosity_002, 0.0, 0.99, "[0, 0.99)");
    std::filesystem::create_directories(o.out);
    if (o.paper != "003") paper002(o);
    if (o.paper != "002") paper003(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
