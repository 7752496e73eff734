// The pipe on soil springs against closed forms (Hetenyi 1946 via REFERENCES.md), plastic slip,
// symmetry, and a long settlement zone.
#include <doctest/doctest.h>

#include <pipedem/beam.hpp>
#include <pipedem/ground.hpp>
#include <pipedem/simulator.hpp>
#include <pipedem/soil.hpp>

namespace springs_test {
using namespace pipedem;
using namespace pipedem::beam;

// paper 002's HDPE pipe
const auto hdpe_section = AnnularSection::from_diameters(0.125, 0.125 - 2 * 0.0114);
const LinearElastic hdpe{1.0e9, 0.46, 950.0};
const double ei = 1.0e9 * hdpe_section.second_moment_m4();
using StaticPipe = Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Static>;

/// A rigid (steel) pipe 2 m long, 20 elements, both ends pulled 20 mm along +x at 10 mm/s
/// through the given springs; the axial force is the ends' reactions.
constexpr double pulled_length_m = 2.0, pull_rate_mps = 0.01;
template <class Springs>
Simulator<Springs, StaticPipe, ground::AxialMovement> pulled_pipe(const Springs& springs) {
  const LinearElastic steel{2e11, 0.3, 7850};
  auto m = Model::straight(Vec3::Zero(), Vec3(pulled_length_m, 0, 0), 20, AnnularSection::from_diameters(0.1778, 0.1690), steel);
  return Simulator<Springs, StaticPipe, ground::AxialMovement>(springs, m, steel, ground::AxialMovement{{pull_rate_mps, 0.02}},
                                                               {PipeEnd::pinned, PipeEnd::pinned});
}
template <class Sim>
double pull_force_n(const Sim& sim) {
  return sim.pipe().reactions()[Model::dof(0, 0)] + sim.pipe().reactions()[Model::dof(20, 0)];
}

TEST_CASE("an infinite pipe on linear springs under a point load: w0 = P lambda / (2k), M0 = P / (4 lambda)") {
  const double k = 1e6, lambda = std::pow(k / (4 * ei), 0.25), l = 24.0 / lambda, p = 1000.0;
  const int n = 600;
  auto m = Model::straight(Vec3(-l / 2, 0, 0), Vec3(l / 2, 0, 0), n, hdpe_section, hdpe);
  m.prescribed.push_back({0, 3, 0.0});  // torsion has no spring
  Simulator<soil::Springs, StaticPipe, none> sim(soil::Springs::linear(k), m, hdpe, {}, {PipeEnd::free, PipeEnd::free});
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  f[Model::dof(n / 2, 2)] = -p;
  sim.step(1.0, f);
  const double w0 = -sim.pipe().displacements()[Model::dof(n / 2, 2)];
  double m0 = 0;
  for (const auto& pt : pipe_profile(sim.pipe())) m0 = std::max(m0, pt.moment_y_nm);
  CHECK(w0 == doctest::Approx(p * lambda / (2 * k)).epsilon(0.01));
  CHECK(m0 == doctest::Approx(p / (4 * lambda)).epsilon(0.01));
  // and along the pipe: w = w0 e^(-lambda x)(cos + sin) at lambda x = 1
  const int at = n / 2 + static_cast<int>(std::lround(1.0 / lambda / (l / n)));
  const double x = at * (l / n) - l / 2;
  CHECK(-sim.pipe().displacements()[Model::dof(static_cast<index_t>(at), 2)] ==
        doctest::Approx(p * lambda / (2 * k) * std::exp(-lambda * x) * (std::cos(lambda * x) + std::sin(lambda * x))).epsilon(0.01));
}

TEST_CASE("strike-slip across an elastic pipe on linear springs: two semi-infinite beams, each moved by half the offset") {
  // By antisymmetry the pipe has w = 0 and M = 0 at the fault, so each half is a semi-infinite beam
  // whose pinned end is displaced by Delta/2 relative to its ground: w_rel = -(Delta/2) e^(-lx) cos lx,
  // |M|max = 0.64479 EI lambda^2 Delta / 2 (REFERENCES.md).
  const double k = 1e6, lambda = std::pow(k / (4 * ei), 0.25), half = 12.0 / lambda, delta = 0.02;
  const int n = 600;
  auto m = Model::straight(Vec3(-half, 0, 0), Vec3(half, 0, 0), n, hdpe_section, hdpe);
  const ground::StrikeSlip fault{0.0, 90.0, {delta, delta}, ground::MovingBlock::both};
  Simulator<soil::Springs, StaticPipe, ground::StrikeSlip> sim(soil::Springs::linear(k), m, hdpe, fault);
  sim.run(0.25);  // four increments to the full offset (linear: any split gives the same end state)
  const auto& u = sim.pipe().displacements();
  double worst = 0, asym = 0;
  for (int j = n / 2 + 1; j <= n; ++j) {
    const double x = m.nodes_m(0, j);
    const double exact = delta / 2 * (1 - std::exp(-lambda * x) * std::cos(lambda * x));
    worst = std::max(worst, std::abs(u[Model::dof(static_cast<index_t>(j), 1)] - exact));
    asym = std::max(asym, std::abs(u[Model::dof(static_cast<index_t>(j), 1)] + u[Model::dof(static_cast<index_t>(n - j), 1)]));
  }
  double peak = 0;
  for (const auto& pt : pipe_profile(sim.pipe())) peak = std::max(peak, std::abs(pt.moment_z_nm));
  CAPTURE(worst / (delta / 2));
  CHECK(worst < 0.01 * delta / 2);
  CHECK(asym < 1e-9 * delta);
  CHECK(peak == doctest::Approx(0.64479 * ei * lambda * lambda * delta / 2).epsilon(0.01));
}

TEST_CASE("a rigid pipe pulled through perfectly plastic axial springs carries T_u L at full slip") {
  const double l = pulled_length_m, tu = 1500.0;
  soil::Springs s = soil::Springs::linear(1e6);
  s.per_length.axial = soil::SpringCapacity::from_yield(tu, 0.003);
  auto sim = pulled_pipe(s);
  double first_slip = 0;
  sim.run(0.05, [&](const auto& sm) {
    if (first_slip == 0 && pull_force_n(sm) >= 0.999999 * tu * l) first_slip = sm.time_s() * pull_rate_mps;
  });
  const double force = pull_force_n(sim);
  CHECK(force == doctest::Approx(tu * l).epsilon(1e-9));
  CHECK(first_slip == doctest::Approx(0.003).epsilon(0.2));  // slips once the pull passes the 3 mm yield
}

TEST_CASE("a symmetric settlement gives a symmetric strain profile; in a long zone the pipe follows W(x)") {
  // ALA springs of paper 003's silty sand on its UPVC pipe (REFERENCES.md), a symmetric cosine trough
  const auto upvc_section = AnnularSection::from_diameters(0.05, 0.05 - 2 * 0.0024);
  const LinearElastic upvc{3.0e9, 0.38, 1400};
  auto m = Model::straight(Vec3::Zero(), Vec3(1.5, 0, 0), 150, upvc_section, upvc);
  const auto springs = soil::Springs::ala({0.05, 0.3, 1631 * 9.81, 34.6, 1210.0});
  ground::FourierProfile trough{0.75, 0.25, -0.02, 0.07, 0.0, 4.3};  // W(0) = 50 mm, no sine term
  const ground::Settlement settle{trough, 0.5, 1.0, 1.0};
  using P = Pipe<EulerBernoulli, LinearElastic, Corotational, Static>;
  Simulator<soil::Springs, P, ground::Settlement> sim(springs, m, upvc, settle, {PipeEnd::pinned, PipeEnd::pinned});
  sim.run(0.05);
  const auto prof = pipe_profile(sim.pipe());
  double biggest = 0, asym = 0;
  for (std::size_t i = 0; i < prof.size(); ++i) {
    biggest = std::max(biggest, std::abs(prof[i].crown_strain));
    asym = std::max(asym, std::abs(prof[i].crown_strain - prof[prof.size() - 1 - i].crown_strain));
  }
  CAPTURE(biggest);
  CHECK(biggest > 1e-4);
  CHECK(asym < 1e-8 * biggest);

  // a zone 100 / lambda long on linear springs: the middle follows the trough within 1 %
  const double k = 1e6, lambda = std::pow(k / (4 * ei), 0.25), zone = 100 / lambda;
  auto lm = Model::straight(Vec3(-zone, 0, 0), Vec3(zone, 0, 0), 800, hdpe_section, hdpe);
  const double w0 = 0.05;
  const ground::Settlement wide{[=](double x) { return std::abs(x) < zone / 2 ? w0 * std::pow(std::cos(pi * x / zone), 2) : 0.0; },
                                -zone / 2, zone / 2, 1.0};
  Simulator<soil::Springs, StaticPipe, ground::Settlement> lsim(soil::Springs::linear(k), lm, hdpe, wide);
  lsim.run(1.0);
  CHECK(-lsim.pipe().displacements()[Model::dof(400, 2)] == doctest::Approx(w0).epsilon(0.01));
}
}  // namespace springs_test

namespace springs_test_more {
using namespace pipedem;

TEST_CASE("the elastic-perfectly plastic spring unloads along its elastic slope, each sense with its own") {
  const soil::ElasticPlasticSpring s{1000.0, 5.0, 4000.0, 40.0};  // uplift-like and bearing-like senses
  double p = 0.0;
  CHECK(s.respond(0.004, p).resistance_n == doctest::Approx(4.0));
  double q = p;
  CHECK(s.respond(0.02, q).resistance_n == doctest::Approx(5.0));  // capped
  CHECK(s.respond(0.02, q).tangent_npm == 0.0);
  const double committed = q;                                       // 0.015: the plastic offset
  CHECK(committed == doctest::Approx(0.015));
  double r = committed;
  CHECK(s.respond(0.018, r).resistance_n == doctest::Approx(1000.0 * (0.018 - 0.015)));  // back along k_plus
  r = committed;
  CHECK(s.respond(0.014, r).resistance_n == doctest::Approx(4000.0 * (0.014 - 0.015)));  // through zero onto k_minus
  r = committed;
  CHECK(s.respond(0.0, r).resistance_n == doctest::Approx(-40.0));                        // the other capacity
}

TEST_CASE("the spring baseline dynamic: a Newmark pipe on springs under a slow strike-slip ends where the static one does") {
  using namespace pipedem::beam;
  const auto sec = AnnularSection::from_diameters(0.125, 0.125 - 2 * 0.0114);
  const LinearElastic mat{1.0e9, 0.46, 950.0};
  auto m = Model::straight(Vec3(-3, 0, 0), Vec3(3, 0, 0), 60, sec, mat);
  const auto springs = soil::Springs::ala({0.125, 0.6, 12000.0, 35.0});
  const ground::StrikeSlip slow{0.0, 90.0, {0.05, 0.05}, ground::MovingBlock::both};  // 1 s
  using Dyn = Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Newmark>;
  using Sta = Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Static>;
  Simulator<soil::Springs, Dyn, ground::StrikeSlip> dynamic(springs, m, mat, slow, {}, Newmark{0.5, 0.25, 0.0, 2e-3});
  Simulator<soil::Springs, Sta, ground::StrikeSlip> statics(springs, m, mat, slow);
  dynamic.run(1e-3);
  statics.run(0.05);
  double worst = 0, peak = 0;
  for (index_t k = 0; k < m.nodes(); ++k) {
    worst = std::max(worst, std::abs(dynamic.pipe().displacements()[Model::dof(k, 1)] - statics.pipe().displacements()[Model::dof(k, 1)]));
    peak = std::max(peak, std::abs(statics.pipe().displacements()[Model::dof(k, 1)]));
  }
  CAPTURE(worst / peak);
  CHECK(worst < 0.01 * peak);
}
}  // namespace springs_test_more

namespace springs_test_hyperbolic {
using namespace pipedem;
using namespace pipedem::beam;

TEST_CASE("the hyperbolic spring: first loading on R = d / (1/k + d/R_u) in any increments, unloading along k") {
  const double k = 1000.0, cap = 5.0, km = 4000.0, capm = 40.0;
  const soil::HyperbolicSpring s{k, cap, km, capm};
  const auto curve = [](double kk, double c, double d) { return d / (1.0 / kk + d / c); };
  // uneven increments: each response on the curve, the tangent its slope
  soil::HyperbolicSpring::State st;
  for (const double d : {1e-4, 3e-3, 3.5e-3, 0.02, 0.021, 0.2}) {
    auto trial = st;
    const auto r = s.respond(d, trial);
    CHECK(r.resistance_n == doctest::Approx(curve(k, cap, d)).epsilon(1e-12));
    const double h = 1e-7 * d;
    CHECK(r.tangent_npm == doctest::Approx((curve(k, cap, d + h) - curve(k, cap, d - h)) / (2 * h)).epsilon(1e-5));
    st = trial;
  }
  const double far = s.respond(2.0, st).resistance_n;  // 400 yield displacements on: near the asymptote
  CHECK(far > 0.997 * cap);
  CHECK(far < cap);
  // from 0.2 m: unloading along k, reloading elastic back to the curve, and on along it
  st = {};
  auto at = [&](double d) { return s.respond(d, st).resistance_n; };
  const double top = at(0.2);
  const auto loaded = st;
  CHECK(at(0.199) == doctest::Approx(top - k * 0.001).epsilon(1e-12));
  st = loaded;
  CHECK(s.respond(0.2, st).resistance_n == doctest::Approx(top).epsilon(1e-12));
  st = loaded;
  (void)at(0.199);
  CHECK(at(0.25) == doctest::Approx(curve(k, cap, 0.25)).epsilon(1e-12));
  // reversed past zero force: the other sense's first loading curve, from the plastic offset
  st = loaded;
  const double offset = loaded.offset_m;
  CHECK(at(offset - 0.01) == doctest::Approx(-curve(km, capm, 0.01)).epsilon(1e-12));
}

TEST_CASE("a rigid pipe pulled through hyperbolic axial springs: the force follows L d / (1/k + d/T_u)") {
  const double l = springs_test::pulled_length_m, tu = 1500.0, k = tu / 0.003;
  soil::HyperbolicSprings s = soil::HyperbolicSprings::linear(1e6);
  s.per_length.axial = soil::SpringCapacity{k, tu};
  auto sim = springs_test::pulled_pipe(s);
  double worst = 0.0;
  sim.run(0.05, [&](const auto& sm) {
    const double slip = springs_test::pull_rate_mps * sm.time_s();
    worst = std::max(worst, std::abs(springs_test::pull_force_n(sm) - l * slip / (1.0 / k + slip / tu)) / (tu * l));
  });
  CAPTURE(worst);
  CHECK(worst < 1e-3);  // 5e-5 measured: the steel pipe's own stretch (the ends are pulled, the middle lags)
}
}  // namespace springs_test_hyperbolic
