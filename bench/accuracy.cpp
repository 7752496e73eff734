// Error against run time (work-precision) for the validation cases that have
// closed forms: each case sweeps its resolution, measures the error against the
// analytic value and the wall time, and writes <out>/accuracy_<case>.csv and a
// log-log PNG of error against time (gnuplot). docs/accuracy.md shows the
// results. Not part of CI (a few minutes); run: build/bench/bench_accuracy
// [--out DIR] [--quick].
//
// Cases and their references (REFERENCES.md):
//  restitution  linear spring-dashpot collision, e = 0.5 and 0.2, against dt /
//  t_c (analytic e, t_c) hertz        Hertz impact, Chung and Ooi (2011) test 1
//  glass, against dt / t_c (Hertz closed forms) frequency    cantilever pipe,
//  third bending frequency against elements (beta_3 L = 7.854757) hetenyi
//  infinite beam on Winkler springs, w0 = P lambda / 2k (Hetenyi 1946), against
//  elements newmark      average-acceleration period of the first cantilever
//  mode against dt / T (the exact
//               period of the discrete model, 2 pi / omega_1)
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <pipedem/pipedem.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif
#include <string>
#include <vector>

#include "../tests/support/beam_modes.hpp"
#include "../tests/support/collision.hpp"

using namespace pipedem;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Runs `run` (returning the relative error) until 50 ms have passed, at least
/// twice; returns the error and the mean wall time of one run, the first
/// (warm-up) run left out of the time.
template <class Run>
std::pair<double, double> measure(Run run) {
  const double error = run();
  int runs = 0;
  const auto t0 = Clock::now();
  do {
    (void)run();
    ++runs;
  } while (seconds_since(t0) < 0.05 || runs < 2);
  return {error, seconds_since(t0) / runs};
}

/// One sweep point: the setting (dt / t_c, or elements), the relative error,
/// the wall time.
struct Point {
  double setting, error, wall_s;
};

/// Writes the CSV and the work-precision plot of one case; prints the observed
/// order between the last two points and the cheapest settings reaching 10 %, 5
/// % and 1 %.
void report(const std::filesystem::path& out, const std::string& name, const std::string& setting_column, const std::string& title,
            const std::vector<std::vector<Point>>& series, const std::vector<std::string>& labels) {
  std::vector<std::string> columns{"series", setting_column, "relative_error", "wall_s"};
  io::CsvTable csv(out / ("accuracy_" + name + ".csv"), columns);
  std::string plot = "set terminal pngcairo size 800,560\nset output 'accuracy_" + name +
                     ".png'\nset logscale xy\nset format y '10^{%L}'\nset grid\nset key bottom left\nset xlabel 'wall "
                     "time per run [s]'\n"
                     "set ylabel 'relative error'\nset title '" +
                     title +
                     "'\nset datafile separator ','\n"
                     "set arrow from graph 0, first 0.01 to graph 1, first 0.01 nohead dt "
                     "2\nplot ";
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (const auto& p : series[s]) csv.add({static_cast<double>(s), p.setting, p.error, p.wall_s});
    plot += std::string(s ? ", " : "") + "'accuracy_" + name + ".csv' using ($1 == " + std::to_string(s) +
            " ? $4 : 1/0):3 with linespoints title '" + labels[s] + "'";
    const auto& v = series[s];
    // observed order between the finest two points in the asymptotic range (1e-6 to 10 %: above
    // round-off and the references' own error)
    double order = 0;
    std::vector<Point> above;
    for (const auto& p : v)
      if (p.error > 1e-6 && p.error < 0.1) above.push_back(p);
    if (above.size() >= 2) {
      const auto& a = above[above.size() - 2];
      const auto& b = above.back();
      order = std::abs(std::log(a.error / b.error) / std::log(a.setting / b.setting));
    }
    std::printf("%s, %s: observed order %.2f;", name.c_str(), labels[s].c_str(), order);
    for (double target : {0.10, 0.05, 0.01}) {
      const auto it = std::find_if(v.begin(), v.end(), [&](const Point& p) { return p.error <= target; });
      if (it == v.end())
        std::printf(" %g %%: not reached;", 100 * target);
      else
        std::printf(" %g %%: %s %.4g (%.3g s);", 100 * target, setting_column.c_str(), it->setting, it->wall_s);
    }
    std::printf("\n");
  }
  csv.write();
  io::run_gnuplot(out / ("accuracy_" + name + ".gp"), plot + "\n");
}

// --- DEM: linear spring-dashpot restitution
// -------------------------------------------------------
std::vector<Point> restitution_sweep(double e, const std::vector<double>& divisions) {
  using Soil = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::BruteForce>;
  constexpr double r = 0.01, m = 0.01, kn = 1e5, v = 0.5, m_eff = m / 2;
  const double zeta = contact::damping_ratio_from_restitution(e);
  const double t_c = pi / (std::sqrt(kn / m_eff) * std::sqrt(1 - zeta * zeta));
  std::vector<Point> out;
  for (double n : divisions) {
    // worst case over contact phases: the error depends on where in a step the
    // contact begins
    const double phases[] = {0.05, 0.3, 0.55, 0.8};
    const auto [worst, wall] = measure([&] {
      double worst = 0;
      for (double phase : phases) {
        Soil soil;
        soil.law.normal_stiffness_npm = kn;
        soil.law.normal_damping_nspm = contact::LinearSpringDashpot::damping_for_restitution(e, kn, m_eff);
        soil.law.no_tension = false;
        soil.time_step.force = true;  // the sweep goes past the 6-contact
                                      // estimate on purpose (one contact here)
        const double cn = soil.law.normal_damping_nspm;
        const auto res = test::collide(soil, r, m, v, t_c / n, phase, false, [&](double ov, double rate) { return kn * ov + cn * rate; });
        worst = std::max({worst, std::abs(res.restitution / e - 1), std::abs(res.duration_s / t_c - 1)});
      }
      return worst;
    });
    out.push_back({1.0 / n, worst, wall / std::size(phases)});
  }
  return out;
}

// --- DEM: Hertz impact
// -------------------------------------------------------------------------------
std::vector<Point> hertz_sweep(const std::vector<double>& divisions) {
  const double r = 0.01, v = 20.0, young = 4.8e10, nu = 0.2,
               rho = 2800;  // Chung and Ooi (2011) test 1, glass
  const double m = rho * 4.0 / 3.0 * pi * r * r * r, m_star = m / 2, r_star = r / 2;
  const double e_star = young / (2 * (1 - nu * nu));
  const double delta = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  const double force = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
  // t_c = 2 (delta_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx = 2.9432 delta_max / v (the 2.868 of
  // REFERENCES.md's closed form is this constant rounded, good to 1e-4 only)
  const double t_c = 2 * delta / v * std::tgamma(1.4) * std::sqrt(pi) / std::tgamma(0.9);
  std::vector<Point> out;
  for (double n : divisions) {
    const auto [err, wall] = measure([&] {
      dem::Soil<contact::HertzMindlin, none, integrate::VelocityVerlet, search::BruteForce> soil;
      soil.law = {.young_modulus_pa = young, .poisson_ratio = nu, .restitution = 1.0};
      soil.time_step.force = true;  // the sweep goes past the 6-contact estimate
                                    // on purpose (one contact here)
      const auto res = test::collide(soil, r, m, v, t_c / n, 0.3, false,
                                     [&](double ov, double) { return 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(ov, 1.5); });
      return std::max({std::abs(res.duration_s / t_c - 1), std::abs(res.max_overlap_m / delta - 1), std::abs(res.max_force_n / force - 1)});
    });
    out.push_back({1.0 / n, err, wall});
  }
  return out;
}

// --- Beam
// ---------------------------------------------------------------------------------------------
const beam::AnnularSection pipe000 = beam::AnnularSection::from_diameters(0.1778, 0.1690);  // paper 000
const beam::LinearElastic steel{2.0e11, 0.3, 7850.0};                                       // density 7850 kg/m^3: not in the paper

/// Bending frequencies in the x-z plane of a cantilever of n elements, rad/s, ascending.
Eigen::VectorXd cantilever_frequencies(int n, double length_m) {
  return test::planar_cantilever_frequencies(beam::Model::straight(Vec3::Zero(), Vec3(length_m, 0, 0), n, pipe000, steel),
                                             beam::MassMatrix::consistent);
}

std::vector<Point> frequency_sweep(const std::vector<int>& counts) {
  const double l = 3.0, ei = steel.young_modulus_pa * pipe000.second_moment_m4(), rho_a = steel.density_kgm3 * pipe000.area_m2();
  const double exact = 7.854757 * 7.854757 * std::sqrt(ei / (rho_a * std::pow(l, 4)));
  std::vector<Point> out;
  for (int n : counts) {
    const auto [err, wall] = measure([&] { return std::abs(cantilever_frequencies(n, l)[2] / exact - 1); });
    out.push_back({static_cast<double>(n), err, wall});
  }
  return out;
}

std::vector<Point> hetenyi_sweep(const std::vector<int>& counts) {
  const double ei = steel.young_modulus_pa * pipe000.second_moment_m4();
  const double k = 4 * ei, lambda = 1.0, p = 1e4,
               length = 16.0;  // lambda = (k / 4EI)^(1/4) = 1 1/m
  std::vector<Point> out;
  for (int n : counts) {
    const auto [err, wall] = measure([&] {
      auto m = beam::Model::straight(Vec3(-0.5 * length, 0, 0), Vec3(0.5 * length, 0, 0), n, pipe000, steel);
      const double h = length / n;
      for (index_t node = 0; node < m.nodes(); ++node) {
        const double trib = (node == 0 || node + 1 == m.nodes()) ? 0.5 * h : h;
        for (int dof : {0, 1, 2}) m.springs.push_back({node, dof, k * trib});
        m.springs.push_back({node, 3, 1.0});
      }
      Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
      f[beam::Model::dof(n / 2, 2)] = -p;
      const auto u = beam::solve_static(m, f);
      return std::abs(-u[beam::Model::dof(n / 2, 2)] / (p * lambda / (2 * k)) - 1);
    });
    out.push_back({static_cast<double>(n), err, wall});
  }
  return out;
}

std::vector<Point> newmark_sweep(const std::vector<double>& ratios) {
  const int n = 10;
  auto model = beam::Model::straight(Vec3::Zero(), Vec3(3.0, 0, 0), n, pipe000, steel);
  model.fix(0);
  const beam::SparseMatrix k = model.stiffness(), mass = model.mass(beam::MassMatrix::consistent);
  const beam::SparseMatrix c(k.rows(), k.cols());
  const Eigen::Index free = static_cast<Eigen::Index>(model.dofs()) - 6;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(k).bottomRightCorner(free, free),
                                                               Eigen::MatrixXd(mass).bottomRightCorner(free, free));
  const double w1 = std::sqrt(es.eigenvalues()[0]), period = 2 * pi / w1;
  Eigen::VectorXd mode = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.dofs()));
  mode.bottomRows(free) = es.eigenvectors().col(0);
  std::vector<Point> out;
  for (double ratio : ratios) {
    const auto [err, wall] = measure([&] {
      const double dt = ratio * period;
      beam::LinearNewmark nm;
      nm.setup(k, mass, c, model.prescribed, dt);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(mode.size());
      beam::LinearNewmark::State s{mode, zero, zero};
      s.a = nm.initial_acceleration(zero, s.u, s.v);
      // ten periods between interpolated downward zero crossings of the modal
      // coordinate
      std::vector<double> crossings;
      double q_prev = mode.dot(mass * s.u), t = 0;
      while (crossings.size() < 11) {
        nm.step(s, zero, zero);
        t += dt;
        const double q = mode.dot(mass * s.u);
        if (q_prev > 0 && q <= 0) crossings.push_back(t - dt * q / (q - q_prev));
        q_prev = q;
      }
      const double measured = (crossings.back() - crossings.front()) / 10;
      return std::abs(measured / period - 1);
    });
    out.push_back({ratio, err, wall});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out = "accuracy";
  bool quick = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--out" && k + 1 < argc)
      out = argv[++k];
    else if (a == "--quick")
      quick = true;
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--quick]\n", argv[0]);
      return 2;
    }
  }
  std::filesystem::create_directories(out);
#if defined(_OPENMP)
  omp_set_num_threads(1);  // single contacts and small beams: threads would only add their overhead
#endif
  const std::vector<double> divisions =
      quick ? std::vector<double>{10, 20, 40, 80} : std::vector<double>{5, 10, 20, 40, 80, 160, 320, 640, 1280, 2560};
  report(out, "restitution", "dt_over_tc", "linear spring-dashpot: e and t_c against dt / t_c",
         {restitution_sweep(0.5, divisions), restitution_sweep(0.2, divisions)}, {"e = 0.5", "e = 0.2"});
  report(out, "hertz", "dt_over_tc", "Hertz impact, Chung and Ooi (2011) glass: t_c, overlap, force", {hertz_sweep(divisions)},
         {"max of the three"});
  const std::vector<int> counts = quick ? std::vector<int>{2, 4, 8} : std::vector<int>{2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64};
  report(out, "frequency", "elements", "cantilever pipe: third bending frequency against elements", {frequency_sweep(counts)},
         {"consistent mass"});
  const std::vector<int> hcounts = quick ? std::vector<int>{20, 40, 80} : std::vector<int>{10, 20, 40, 80, 160, 320, 640, 1280};
  report(out, "hetenyi", "elements",
         "beam on Winkler springs (Hetenyi 1946): w0 against elements (16 m, "
         "lambda 1/m)",
         {hetenyi_sweep(hcounts)}, {"nodal springs"});
  const std::vector<double> ratios =
      quick ? std::vector<double>{0.1, 0.05} : std::vector<double>{0.2, 0.1, 0.05, 0.025, 0.0125, 0.00625, 0.003125};
  report(out, "newmark", "dt_over_period", "Newmark average acceleration: first-mode period against dt / T", {newmark_sweep(ratios)},
         {"beta 1/4, gamma 1/2"});
  std::printf("wrote %s/accuracy_*.csv and .png\n", out.string().c_str());
  return 0;
}
