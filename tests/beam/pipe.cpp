// beam::Pipe composed from its policies: each solver and kinematics against an independent
// implementation (the linear integrators on assembled matrices, the static solver) or a closed form.
#include <doctest/doctest.h>

#include <fstream>
#include <pipedem/beam.hpp>
#include <string>

namespace pipe_test {
using namespace pipedem;
using namespace pipedem::beam;

const auto tube = AnnularSection::from_diameters(0.1778, 0.1690);  // paper 000's pipe
const LinearElastic steel{2.0e11, 0.3, 7850.0};

Model cantilever(int n, double l = 2.4) {
  auto m = Model::straight(Vec3::Zero(), Vec3(l, 0, 0), n, tube, steel);
  m.fix(0);
  return m;
}

TEST_CASE("Newmark pipe, elastic and small displacement: the linear Newmark trajectory, one factorisation") {
  auto m = cantilever(10);
  const auto n = static_cast<Eigen::Index>(m.dofs());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  f[Model::dof(10, 2)] = -1e4;
  f[Model::dof(10, 1)] = 3e3;
  const double dt = 2e-4, alpha = 1.631, beta = 0.1083e-3;  // paper 000's Rayleigh coefficients
  Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Newmark> pipe(m, steel, Newmark{0.5, 0.25, alpha, beta});
  const SparseMatrix k = m.stiffness(), mass = m.mass();
  LinearNewmark ref;
  ref.setup(k, mass, rayleigh_damping(mass, k, alpha, beta), m.prescribed, dt);
  LinearNewmark::State s{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  double worst = 0, peak = 0;
  Eigen::VectorXd u1;
  for (int step = 0; step < 500; ++step) {
    pipe.advance(dt, f);
    if (step == 0) u1 = pipe.displacements();
    ref.step(s, f, Eigen::VectorXd::Zero(n));
    worst = std::max(worst, (pipe.displacements() - s.u).cwiseAbs().maxCoeff());
    peak = std::max(peak, s.u.cwiseAbs().maxCoeff());
  }
  CAPTURE(worst / peak);
  CHECK(worst / peak < 1e-9);
  CHECK((pipe.velocities() - s.v).norm() <= 1e-8 * s.v.norm());
  CHECK(pipe.factorisations() == 1);  // the tangent never changed
  // the energy account against the assembled matrices: kinetic 1/2 v^T M v, internal work equal to the
  // strain energy 1/2 u^T K u (linear), and the balance closed (average acceleration: exactly)
  const auto e = pipe.energy();
  const double strain = 0.5 * s.u.dot(k * s.u), kinetic = 0.5 * s.v.dot(mass * s.v);
  MESSAGE("load work " << e.load_work_j << " J: kinetic " << e.kinetic_j << ", internal " << e.internal_work_j << ", damping " << e.damping_j
                       << "; balance error " << e.balance_error_j());
  CHECK(e.kinetic_j == doctest::Approx(kinetic).epsilon(1e-6));
  CHECK(e.internal_work_j == doctest::Approx(strain).epsilon(1e-6));
  // the load is 0 at the start and f from the first step on: trapezoidal work f . (u - u_1 / 2)
  CHECK(e.load_work_j == doctest::Approx(f.dot(s.u - 0.5 * u1)).epsilon(1e-9));
  CHECK(e.damping_j > 0.0);
  CHECK(std::abs(e.balance_error_j()) < 1e-8 * e.load_work_j);
}

TEST_CASE("Newmark pipe, bilinear steel: a slow tip load ramp past yield ends where the static solver does") {
  // Quasi-static limit of the dynamic solver: ramp over ~60 periods of the first mode with 5 %
  // damping; the plastic tip deflection must match the static Newton solution of the same load.
  const double sy = 2.41e8, o = 0.1778, l = 2.4;
  const double p_yield = sy * tube.second_moment_m4() / (0.5 * o) / l, p_end = 1.15 * p_yield;
  const BilinearSteel mat{2.0e11, 1.4e9, sy, -sy, 7850};
  auto m = cantilever(8, l);
  const auto n = static_cast<Eigen::Index>(m.dofs());
  const double omega1 = 3.516 * std::sqrt(2.0e11 * tube.second_moment_m4() / (7850 * tube.area_m2() * l * l * l * l));
  const double ramp_s = 60 * 2 * pi / omega1, dt = ramp_s / 3000;
  Pipe<EulerBernoulli, BilinearSteel, SmallDisplacement, Newmark> dynamic(m, mat, Newmark{0.5, 0.25, 2 * 0.05 * omega1, 0.0});
  Pipe<EulerBernoulli, BilinearSteel, SmallDisplacement, Static> statics(m, mat);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (int step = 1; step <= 3000; ++step) {
    f[Model::dof(8, 2)] = -p_end * step / 3000.0;
    dynamic.advance(dt, f);
  }
  for (int step = 1; step <= 20; ++step) {
    f[Model::dof(8, 2)] = -p_end * step / 20.0;
    statics.advance(1.0, f);
  }
  const double wd = dynamic.displacements()[Model::dof(8, 2)], ws = statics.displacements()[Model::dof(8, 2)];
  CAPTURE(wd);
  CAPTURE(ws);
  CHECK(statics.element(0).section(0).max_equivalent_plastic_strain() > 0.0);  // it did yield
  CHECK(wd == doctest::Approx(ws).epsilon(0.01));
  CHECK(dynamic.factorisations() > 1);  // refactorised once the root yielded
  CHECK(dynamic.factorisations() < 3000);
  // the account closes through yield too (Newmark's identity holds for any internal force), and
  // unloading leaves the plastic work behind as internal work
  for (int step = 1; step <= 3000; ++step) {
    f[Model::dof(8, 2)] = -p_end * (1.0 - step / 3000.0);
    dynamic.advance(dt, f);
  }
  const auto e = dynamic.energy();
  const double elastic_at_yield = 0.5 * p_yield * p_yield * l * l * l / (3 * 2.0e11 * tube.second_moment_m4());
  MESSAGE("after unloading: internal work " << e.internal_work_j << " J (the elastic energy at first yield was " << elastic_at_yield << "), damping "
                                            << e.damping_j << ", balance error " << e.balance_error_j());
  CHECK(std::abs(e.balance_error_j()) < 1e-6 * e.load_work_j + 1e-9);
  CHECK(e.internal_work_j > 0.0);
  CHECK(dynamic.displacements()[Model::dof(8, 2)] < -1e-5);  // a permanent set
}

TEST_CASE("Newmark pipe, corotational: a small vibration is the small-displacement one") {
  auto m = cantilever(10);
  const auto n = static_cast<Eigen::Index>(m.dofs());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  f[Model::dof(10, 2)] = -10.0;  // tip deflection ~1e-5 of the length
  f[Model::dof(10, 1)] = 4.0;
  Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Newmark> small(m, steel);
  Pipe<EulerBernoulli, LinearElastic, Corotational, Newmark> large(m, steel);
  double worst = 0, peak = 0;
  for (int step = 0; step < 300; ++step) {
    small.advance(2e-4, f);
    large.advance(2e-4, f);
    worst = std::max(worst, (small.displacements() - large.displacements()).segment<3>(60).norm());
    peak = std::max(peak, small.displacements().segment<3>(60).norm());
  }
  CAPTURE(worst / peak);
  CHECK(worst / peak < 1e-4);
}

TEST_CASE("a pipe started bent in its static shape under its load stays there; started straight, it swings") {
  // A fixed-fixed span under a uniform load q (consistent nodal loads): the static solver's shape,
  // whose midspan deflection is q L^4 / (384 EI) (exact at the nodes of Hermite elements), is the
  // rest state of the dynamic pipe under the same load. Started in it, the Newmark pipe stays
  // (a bed's pipe handed on, beam::Pipe::start_deflected); started straight, it swings about it.
  const double l = 2.4, q = 2e3, sy = 2.41e8;
  const BilinearSteel mat{2.0e11, 1.4e9, sy, -sy, 7850};
  const int elements = 20;
  auto m = Model::straight(Vec3::Zero(), Vec3(l, 0, 0), elements, tube, steel);
  m.fix(0);
  m.fix(elements);
  const auto n = static_cast<Eigen::Index>(m.dofs());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  const double le = l / elements;
  for (int e = 0; e < elements; ++e) {
    f[Model::dof(e, 2)] -= 0.5 * q * le, f[Model::dof(e + 1, 2)] -= 0.5 * q * le;
    f[Model::dof(e, 4)] += q * le * le / 12, f[Model::dof(e + 1, 4)] -= q * le * le / 12;  // -q along z: M_y = +-q l^2 / 12
  }
  Pipe<EulerBernoulli, BilinearSteel, Corotational, Static> statics(m, mat);
  statics.advance(1.0, f);
  const Eigen::VectorXd rest = statics.displacements();
  const double mid = rest[Model::dof(elements / 2, 2)], analytic = -q * l * l * l * l / (384 * 2.0e11 * tube.second_moment_m4());
  CAPTURE(mid);
  CAPTURE(analytic);
  CHECK(mid == doctest::Approx(analytic).epsilon(0.02));  // the fibres' EI, 16 x 4 of them, within 2 %
  const double dt = 2e-4, alpha = 1.631, beta = 0.1083e-3;  // paper 000's Rayleigh coefficients
  Pipe<EulerBernoulli, BilinearSteel, Corotational, Newmark> bent(m, mat, Newmark{0.5, 0.25, alpha, beta}),
      straight(m, mat, Newmark{0.5, 0.25, alpha, beta});
  bent.start_deflected(rest);
  double drift_bent = 0, drift_straight = 0;
  for (int step = 0; step < 200; ++step) {
    bent.advance(dt, f);
    straight.advance(dt, f);
    drift_bent = std::max(drift_bent, (bent.displacements() - rest).cwiseAbs().maxCoeff());
    drift_straight = std::max(drift_straight, (straight.displacements() - rest).cwiseAbs().maxCoeff());
  }
  MESSAGE("largest distance from the static shape over 200 steps: started bent " << drift_bent << " m, started straight " << drift_straight
                                                                                 << " m (midspan " << mid << " m)");
  CHECK(drift_bent < 1e-6 * std::abs(mid));
  CHECK(drift_straight > 0.5 * std::abs(mid));  // the control
  Eigen::VectorXd wrong = rest;
  wrong[Model::dof(0, 2)] = 1e-3;  // a fixed DOF away from its prescribed value
  CHECK_THROWS_AS(bent.start_deflected(wrong), input_error);
  CHECK_THROWS_AS(bent.start_deflected(Eigen::VectorXd::Zero(6)), input_error);
}

TEST_CASE("central-difference pipe: the linear explicit trajectory, and a step above the limit refused") {
  auto m = cantilever(10);
  m.fix(10);
  const auto n = static_cast<Eigen::Index>(m.dofs());
  using Explicit = Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, CentralDifference>;
  Explicit pipe(m, steel, CentralDifference{1.631, 0.0, false});
  const SparseMatrix k = m.stiffness(), mass = m.mass(MassMatrix::lumped);
  const double limit = LinearCentralDifference::stable_step_s(k, mass, 1.631, 0.0, m.prescribed);
  CHECK(pipe.stable_step_s() == doctest::Approx(limit).epsilon(1e-12));
  const double dt = 0.9 * limit;
  LinearCentralDifference ref;
  ref.setup(k, mass, 1.631, 0.0, m.prescribed, dt);
  LinearCentralDifference::State s{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  f[Model::dof(5, 2)] = -1e4;
  double worst = 0, peak = 0;
  for (int step = 0; step < 2000; ++step) {
    pipe.advance(dt, f);
    ref.step(s, f, Eigen::VectorXd::Zero(n));
    worst = std::max(worst, (pipe.displacements() - s.u).cwiseAbs().maxCoeff());
    peak = std::max(peak, s.u.cwiseAbs().maxCoeff());
  }
  CHECK(worst / peak < 1e-9);
  Explicit too_large(m, steel, CentralDifference{1.631, 0.0, false});
  CHECK_THROWS_AS(too_large.advance(1.01 * limit, f), input_error);
}

TEST_CASE("an end that follows a displacement history: the static pipe takes the prescribed values") {
  // a pinned-pinned elastic pipe whose right end rises as 0.01 t m: the linear solution scaled by t
  auto m = Model::straight(Vec3::Zero(), Vec3(2.4, 0, 0), 8, tube, steel);
  m.fix(0);
  for (int k = 0; k < 6; ++k) m.prescribed.push_back({8, k, 0.0, k == 2 ? std::function<double(double)>([](double t) { return 0.01 * t; }) : nullptr});
  Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Static> pipe(m, steel);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  for (int k = 0; k < 3; ++k) pipe.advance(1.0, zero);
  CHECK(pipe.displacements()[Model::dof(8, 2)] == doctest::Approx(0.03).epsilon(1e-12));
  // fixed-fixed beam with one end displaced by d: M at the ends 6 EI d / L^2, shear 12 EI d / L^3
  const double ei = 2.0e11 * tube.second_moment_m4(), l = 2.4;
  CHECK(pipe.reactions()[Model::dof(8, 2)] == doctest::Approx(12 * ei * 0.03 / (l * l * l)).epsilon(1e-9));
  const auto profile = pipe_profile(pipe);
  CHECK(std::abs(profile.front().moment_y_nm) == doctest::Approx(6 * ei * 0.03 / (l * l)).epsilon(1e-9));
  CHECK(profile.front().moment_y_nm == doctest::Approx(-profile.back().moment_y_nm).epsilon(1e-9));
}

TEST_CASE("the pipe profile: a cantilever's moments -P (L - x) and crown strains, and its CSV") {
  const double l = 2.4, p = 5e3;
  auto m = cantilever(6, l);
  Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Static> pipe(m, steel);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  f[Model::dof(6, 2)] = -p;
  pipe.advance(1.0, f);
  const double ei = 2.0e11 * tube.second_moment_m4();
  for (const auto& pt : pipe_profile(pipe)) {
    CHECK(pt.moment_y_nm == doctest::Approx(-p * (l - pt.x_m)).epsilon(1e-9));  // hogging: crown in tension
    CHECK(pt.crown_strain == doctest::Approx(p * (l - pt.x_m) * 0.5 * 0.1778 / ei).epsilon(1e-9));
  }
  const auto path = std::filesystem::temp_directory_path() / "pipedem_pipe_profile_test.csv";
  write_pipe_profile(path, pipe);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  CHECK(header.rfind("time_s,element,x_m", 0) == 0);
  CHECK(rows == 18);
  std::filesystem::remove(path);
}

TEST_CASE("a profile's change since a reference state: superposition of two tip loads on a linear cantilever") {
  // small displacement, linear: the change from load A to load B is the profile under B - A alone
  const double l = 2.4;
  auto m = cantilever(6, l);
  using Linear = Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Static>;
  auto tip = [&](double fz, double fy) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
    f[Model::dof(6, 2)] = fz;
    f[Model::dof(6, 1)] = fy;
    Linear pipe(m, steel);
    pipe.advance(1.0, f);
    return pipe_profile(pipe);
  };
  const auto a = tip(-3e3, 1e3), b = tip(-8e3, -2e3), difference = tip(-5e3, -3e3);
  const auto change = profile_change(b, a);
  REQUIRE(change.size() == difference.size());
  const double ei = 2.0e11 * tube.second_moment_m4();
  for (std::size_t k = 0; k < change.size(); ++k) {
    const double scale_m = 8e3 * l * l * l / ei, scale_nm = 8e3 * l;
    CHECK(std::abs(change[k].displacement_m.z() - difference[k].displacement_m.z()) < 1e-9 * scale_m);
    CHECK(std::abs(change[k].displacement_m.y() - difference[k].displacement_m.y()) < 1e-9 * scale_m);
    CHECK(std::abs(change[k].moment_y_nm - difference[k].moment_y_nm) < 1e-9 * scale_nm);
    CHECK(std::abs(change[k].moment_z_nm - difference[k].moment_z_nm) < 1e-9 * scale_nm);
    const double strain_scale = scale_nm * 0.5 * 0.1778 / ei;
    CHECK(std::abs(change[k].crown_strain - difference[k].crown_strain) < 1e-9 * strain_scale);
    CHECK(std::abs(change[k].springline_minus_y_strain - difference[k].springline_minus_y_strain) < 1e-9 * strain_scale);
  }
  CHECK_THROWS_AS(profile_change(b, std::vector<ProfilePoint>(a.begin(), a.end() - 1)), input_error);
}

TEST_CASE("bad solver input names the field") {
  auto m = cantilever(2);
  using P = Pipe<EulerBernoulli, LinearElastic, SmallDisplacement, Newmark>;
  CHECK_THROWS_WITH_AS(P(m, steel, Newmark{0.4, 0.25}), doctest::Contains("newmark.gamma"), input_error);
  CHECK_THROWS_WITH_AS(P(m, steel, Newmark{0.5, 0.25, -1.0}), doctest::Contains("rayleigh_alpha"), input_error);
  P pipe(m, steel);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  CHECK_THROWS_WITH_AS(pipe.advance(0.0, zero), doctest::Contains("pipe.dt_s"), input_error);
  Eigen::VectorXd nan = zero;
  nan[7] = std::nan("");
  CHECK_THROWS_WITH_AS(pipe.advance(1e-3, nan), doctest::Contains("pipe load"), input_error);
}
}  // namespace pipe_test
