// Where the energy balance error of a DEM impact comes from (docs/dem.md, "Energy balance"): an
// oblique impact of two spheres (tests/dem/energy.cpp's) with one ingredient switched at a time,
// at 0.2, 0.1 and 0.05 of the estimated stable step. Prints the balance error over the kinetic
// energy lost. The account sums each force's work as velocity Verlet applies it, so what remains is
// the integration error of the springs.
#include <pipedem/pipedem.hpp>

#include <cstdio>
namespace {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
using S = dem::Soil<Law, none, integrate::VelocityVerlet, search::VerletCells, none, none, dem::TrackEnergy>;
double run(double frac, double e_rest, double ct, double mu, double kt_ratio, bool no_tension, double spin) {
  const double r = 0.01, density = 2500, kn = 1e4, mass = density * 4.0 / 3.0 * pi * r * r * r;
  S s; s.warn = [](const std::string&) {}; s.gravity_mps2.setZero(); s.time_step.recommended_fraction = frac;
  s.law = {.normal_stiffness_npm = kn, .tangential_stiffness_npm = kt_ratio * kn,
           .normal_damping_nspm = e_rest < 1 ? Law::damping_for_restitution(e_rest, kn, 0.5 * mass) : 0.0, .tangential_damping_nspm = ct,
           .friction_coefficient = mu, .no_tension = no_tension};
  s.particles.add(Vec3(-1.05 * r, 0.4 * r, 0), r, density, Vec3(0.5, 0.3, 0));
  s.particles.add(Vec3(1.05 * r, -0.4 * r, 0), r, density, Vec3(-0.5, -0.3, 0.1));
  s.particles.spin_radps.col(0) = Vec3(0, 0, spin);
  s.prepare();
  const double e0 = s.particles.kinetic_energy_j();
  bool touched = false;
  for (int k = 0; k < 2000000 && !(touched && s.touching_pairs() == 0); ++k) { s.step(); touched = touched || s.touching_pairs() > 0; }
  s.run(10);
  auto e = s.energy();
  return e.balance_error_j() / (e0 - s.particles.kinetic_energy_j() + 1e-300);
}
}  // namespace

int main() {
  struct V { const char* name; double e, ct, mu, kt; bool nt; double spin; };
  V vs[] = {{"full", 0.5, 0.2, 0.3, 2.0/7, true, 20}, {"no ct", 0.5, 0, 0.3, 2.0/7, true, 20}, {"mu 0", 0.5, 0.2, 0.0, 2.0/7, true, 20},
            {"e 1 (no cn)", 1.0, 0.2, 0.3, 2.0/7, true, 20}, {"tension ok", 0.5, 0.2, 0.3, 2.0/7, false, 20}, {"no spin", 0.5, 0.2, 0.3, 2.0/7, true, 0},
            {"mu 10 (stick)", 0.5, 0.0, 10, 2.0/7, true, 20}, {"normal only", 0.5, 0, 0, 0, true, 0}, {"normal only tension", 0.5, 0, 0, 0, false, 0}};
  std::printf("%-22s %10s %10s %10s\n", "variant", "0.2", "0.1", "0.05");
  for (auto v : vs) std::printf("%-22s %10.3g %10.3g %10.3g\n", v.name, run(0.2, v.e, v.ct, v.mu, v.kt, v.nt, v.spin), run(0.1, v.e, v.ct, v.mu, v.kt, v.nt, v.spin), run(0.05, v.e, v.ct, v.mu, v.kt, v.nt, v.spin));
}
