// Stiff and extreme DEM cases (issue 7): a 1:10 size ratio in one packing, an impact that reaches
// 10 % overlap, a very light sphere under a very heavy one. Each is run twice. Without dissipation
// (linear springs, no dashpot, no friction) its energy is known from outside the code: kinetic +
// gravitational + the springs' 1/2 kn delta^2 summed by brute force over every pair and wall,
// against the initial energy. With dashpots, friction and local damping the soil's energy account
// (dem::TrackEnergy) sums each dissipation from its own work, and stored + dissipated must equal the
// initial energy. At 0.2 of the estimated limit the balance closes within 1 %; at 0.9 it stays
// bounded (no NaN, nothing leaves the box, stored energy never more than 10 % above the initial).
// In the slow suite: the sanitizer pass leaves them out.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <pipedem/pipedem.hpp>

namespace dem_stability_test {
using namespace pipedem;
using Soil = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::VerletCells>;
using Dissipative = dem::Soil<contact::LinearSpringDashpot, none, integrate::LocalDamping<>, search::VerletCells, none, none, dem::TrackEnergy>;
constexpr double kn = 1e4, g = 9.81;

/// Kinetic + gravitational (z up from 0) + elastic energy of linear springs between every pair and
/// against every plane wall, by brute force.
double total_energy(const Soil& s) {
  const auto& p = s.particles;
  double e = p.kinetic_energy_j();
  for (index_t i = 0; i < p.size(); ++i) {
    e += p.mass_kg[i] * g * p.position_m(2, i);
    for (index_t j = i + 1; j < p.size(); ++j) {
      const double d = p.radius_m[i] + p.radius_m[j] - (p.position_m.col(i) - p.position_m.col(j)).norm();
      if (d > 0) e += 0.5 * kn * d * d;
    }
    for (const auto& w : s.walls) {
      const double d = p.radius_m[i] - (p.position_m.col(i) - w.point_m).dot(w.normal);
      if (d > 0) e += 0.5 * kn * d * d;
    }
  }
  return e;
}

template <class S = Soil>
S frictionless_box(double side_m, double height_m) {
  S s;
  s.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 0.0, .friction_coefficient = 0.0};
  s.gravity_mps2 = Vec3(0, 0, -g);
  s.walls = {walls::Wall::plane(Vec3::Zero(), Vec3::UnitX()), walls::Wall::plane(Vec3(side_m, 0, 0), -Vec3::UnitX()),
             walls::Wall::plane(Vec3::Zero(), Vec3::UnitY()), walls::Wall::plane(Vec3(0, side_m, 0), -Vec3::UnitY()),
             walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ()), walls::Wall::plane(Vec3(0, 0, height_m), -Vec3::UnitZ())};
  s.warn = [](const std::string&) {};
  return s;
}

struct Outcome {
  double worst_energy_error = 0;  ///< max over the run of |E - E0| / E0
  double max_overlap_ratio = 0;   ///< largest overlap over the smaller radius of its pair
  double max_stored_ratio = 0;    ///< largest (kinetic + elastic + potential) / (initial + work in)
  double dissipated_ratio = 0;    ///< dissipated / initial at the end
  bool finite = true, inside = true;
};

/// Runs `steps` at `fraction` of the estimated limit, sampling the energy every `every` steps.
Outcome run(Soil s, double fraction, int steps, int every, double side_m, double height_m) {
  s.time_step.recommended_fraction = fraction;
  s.prepare();
  const double e0 = total_energy(s);
  Outcome out;
  for (int k = 1; k <= steps; ++k) {
    s.step();
    if (k % every) continue;
    const auto& p = s.particles;
    out.finite = out.finite && p.position_m.allFinite() && p.velocity_mps.allFinite();
    if (!out.finite) break;
    for (index_t i = 0; i < p.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        const double hi = c == 2 ? height_m : side_m;
        out.inside = out.inside && p.position_m(c, i) > 0 && p.position_m(c, i) < hi;
      }
      for (index_t j = i + 1; j < p.size(); ++j) {
        const double d = p.radius_m[i] + p.radius_m[j] - (p.position_m.col(i) - p.position_m.col(j)).norm();
        out.max_overlap_ratio = std::max(out.max_overlap_ratio, d / std::min(p.radius_m[i], p.radius_m[j]));
      }
    }
    out.worst_energy_error = std::max(out.worst_energy_error, std::abs(total_energy(s) / e0 - 1));
  }
  return out;
}

/// The same scene with dashpots (restitution 0.5 for two of the lightest particles), friction
/// 0.5 and local damping 0.1, run with the energy account: the worst |balance error| over the run,
/// relative to the initial energy (potential zero at the floor), and the largest stored energy.
Outcome run_dissipative(const Soil& conservative, double fraction, int steps, int every, double side_m, double height_m) {
  Dissipative s;
  s.warn = [](const std::string&) {};
  s.gravity_mps2 = conservative.gravity_mps2;
  s.walls = conservative.walls;
  s.particles = conservative.particles;
  // the lightest pair's dashpot for restitution 0.5 (heavier pairs bounce more; a dashpot sized
  // for the heavy ones would set a step the light ones cannot take)
  const double m_eff = 0.5 * conservative.particles.mass_kg.minCoeff();
  s.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = 0.5 * kn,
           .normal_damping_nspm = contact::LinearSpringDashpot::damping_for_restitution(0.5, kn, m_eff), .friction_coefficient = 0.5};
  s.integrator.coefficient = 0.1;
  s.time_step.recommended_fraction = fraction;
  s.prepare();
  const double e0 = s.energy().initial_j;
  Outcome out;
  for (int k = 1; k <= steps; ++k) {
    s.step();
    if (k % every) continue;
    const auto& q = s.particles;
    out.finite = out.finite && q.position_m.allFinite() && q.velocity_mps.allFinite();
    if (!out.finite) break;
    for (index_t i = 0; i < q.size(); ++i)
      for (int c = 0; c < 3; ++c) out.inside = out.inside && q.position_m(c, i) > 0 && q.position_m(c, i) < (c == 2 ? height_m : side_m);
    const auto e = s.energy();
    out.worst_energy_error = std::max(out.worst_energy_error, std::abs(e.balance_error_j()) / e0);
    out.max_stored_ratio = std::max(out.max_stored_ratio, (e.kinetic_j + e.elastic_j + e.potential_j) / (e0 + e.work_in_j()));
    out.dissipated_ratio = e.dissipated_j() / e0;
  }
  return out;
}

void check_dissipative(const Outcome& fine, const Outcome& coarse) {
  MESSAGE("with dissipation (" << fine.dissipated_ratio << " of the initial energy dissipated): balance error at 0.2 of the limit "
                               << fine.worst_energy_error << ", at 0.9 " << coarse.worst_energy_error << "; largest stored / initial at 0.9 "
                               << coarse.max_stored_ratio);
  CHECK(fine.finite);
  CHECK(fine.inside);
  CHECK(fine.dissipated_ratio > 0.01);  // there was something to account for
  CHECK(fine.worst_energy_error < 0.01);
  CHECK(coarse.finite);
  CHECK(coarse.inside);
  CHECK(coarse.max_stored_ratio < 1.10);
}

void check(const Outcome& fine, const Outcome& coarse) {
  MESSAGE("energy error at 0.2 of the limit " << fine.worst_energy_error << ", at 0.9 " << coarse.worst_energy_error
                                             << "; largest overlap / radius " << fine.max_overlap_ratio << " and " << coarse.max_overlap_ratio);
  CHECK(fine.finite);
  CHECK(fine.inside);
  CHECK(fine.worst_energy_error < 0.01);  // 0.2 of the limit: the energy closes within 1 %
  CHECK(coarse.finite);
  CHECK(coarse.inside);
  CHECK(coarse.worst_energy_error < 0.10);  // 0.9 of the limit: bounded
}

TEST_CASE("size ratio 1:10 in one packing: energy within 1 % at 0.2 of the limit, bounded at 0.9" * doctest::test_suite("slow")) {
  const double side = 0.08, height = 0.2, r_small = 0.001, r_large = 0.01;
  auto s = frictionless_box(side, height);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // four large spheres low in the box, small ones in layers above them, all at rest
  for (int k = 0; k < 4; ++k) s.particles.add(Vec3(0.02 + 0.04 * (k % 2), 0.02 + 0.04 * (k / 2), 0.012 + 0.002 * u(rng)), r_large, 2500);
  for (int iz = 0; iz < 4; ++iz)
    for (int ix = 0; ix < 12; ++ix)
      for (int iy = 0; iy < 12; ++iy)
        s.particles.add(Vec3(0.004 + 0.0065 * ix + 0.0005 * u(rng), 0.004 + 0.0065 * iy + 0.0005 * u(rng), 0.03 + 0.0045 * iz), r_small,
                        2500);
  // 20,000 steps at 0.2 (0.1 s): the small spheres fall 6 mm onto the large ones and bounce on
  const auto fine = run(s, 0.2, 20000, 100, side, height);
  const auto coarse = run(s, 0.9, 20000, 100, side, height);
  check(fine, coarse);
  check_dissipative(run_dissipative(s, 0.2, 20000, 100, side, height), run_dissipative(s, 0.9, 20000, 100, side, height));
}

TEST_CASE("an impact that reaches 10 % overlap: the analytic overlap, energy within 1 % at 0.2, bounded at 0.9" * doctest::test_suite("slow")) {
  // two spheres r = 1 cm head-on; v chosen so that delta_max = v sqrt(m_eff / kn) = 0.1 r
  const double r = 0.01, side = 0.2;
  auto s = frictionless_box(side, side);
  s.gravity_mps2.setZero();
  const double m = 2500 * 4.0 / 3.0 * pi * r * r * r, v = 0.1 * r / std::sqrt(0.5 * m / kn);
  s.particles.add(Vec3(0.1 - 1.5 * r, 0.1, 0.1), r, 2500, Vec3(0.5 * v, 0, 0));
  s.particles.add(Vec3(0.1 + 1.5 * r, 0.1, 0.1), r, 2500, Vec3(-0.5 * v, 0, 0));
  // (total_energy's gravity term is a constant here: the impact is horizontal at one height)
  const auto fine = run(s, 0.2, 3000, 1, side, side);
  const auto coarse = run(s, 0.9, 3000, 1, side, side);
  CHECK(fine.max_overlap_ratio == doctest::Approx(0.1).epsilon(0.01));
  check(fine, coarse);
  check_dissipative(run_dissipative(s, 0.2, 3000, 1, side, side), run_dissipative(s, 0.9, 3000, 1, side, side));
}

TEST_CASE("a sphere 1e4 times lighter under a heavy one on the floor: energy within 1 % at 0.2, bounded at 0.9" * doctest::test_suite("slow")) {
  const double r = 0.01, side = 0.1, height = 0.2;
  auto s = frictionless_box(side, height);
  s.particles.add(Vec3(0.05, 0.05, r), r, 10.0);                 // light, on the floor
  s.particles.add(Vec3(0.05, 0.05, 3.2 * r), r, 1e5);            // heavy, dropped from 2 mm above it
  const auto fine = run(s, 0.2, 20000, 20, side, height);
  const auto coarse = run(s, 0.9, 20000, 20, side, height);
  check(fine, coarse);
  check_dissipative(run_dissipative(s, 0.2, 20000, 20, side, height), run_dissipative(s, 0.9, 20000, 20, side, height));
  // the light sphere sets the step: sqrt(m_light / (6 kn)), the set-up estimate's six contacts
  auto p = s;
  p.prepare();
  const double m_light = 10.0 * 4.0 / 3.0 * pi * r * r * r;
  CHECK(p.setup_time_step_limit_s() <= 2.0 * std::sqrt(m_light / (6 * kn)) * 1.0001);
}
}  // namespace dem_stability_test
