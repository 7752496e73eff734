#pragma once
// The peers' settle scene (../shared/peers/README.md): monodisperse spheres r = 5 mm, 2500 kg/m^3,
// linear contact kn = 5e4 N/m, kt = 1.5e4 N/m, viscous normal damping m_eff * 3767 1/s * v_n
// (restitution 0.5 between two spheres), no tangential damping, mu = 0.5, walls at x = 0, L,
// y = 0, L, z = 0 with the same law, gravity 9.81 m/s^2, dt = 2.37e-5 s. LAMMPS's gran/hooke/history
// lets the damping pull at the end of a contact, so the contact ends at zero overlap.
#include <pipedem/pipedem.hpp>

#include <fstream>
#include <random>
#include <string>

namespace settle {

using Soil = pipedem::dem::Soil<pipedem::contact::LinearSpringDashpot, pipedem::none, pipedem::integrate::VelocityVerlet,
                                pipedem::search::VerletCells>;

inline constexpr double radius_m = 0.005, density_kgm3 = 2500.0, time_step_s = 2.37e-5;

/// Law, walls of a box of side `side_m` (open at the top) and the step.
inline void configure(Soil& soil, double side_m) {
  using namespace pipedem;
  soil.law = {.normal_stiffness_npm = 5e4, .tangential_stiffness_npm = 1.5e4, .normal_damping_per_mass_ps = 3767,
              .friction_coefficient = 0.5, .no_tension = false};
  soil.walls = {walls::Wall::plane(Vec3::Zero(), Vec3::UnitX()), walls::Wall::plane(Vec3(side_m, 0, 0), -Vec3::UnitX()),
                walls::Wall::plane(Vec3::Zero(), Vec3::UnitY()), walls::Wall::plane(Vec3(0, side_m, 0), -Vec3::UnitY()),
                walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ())};
  soil.time_step.time_step_s = time_step_s;
  soil.search.skin = 0.2 * radius_m;
}

/// The state compare.sh writes (gen_lattice.py): first line "Lx Ly Lz", then "x y z" per sphere.
/// Returns the box side.
inline double load_points(Soil& soil, const std::string& path) {
  std::ifstream in(path);
  double lx = 0, ly = 0, lz = 0;
  if (!(in >> lx >> ly >> lz)) throw pipedem::input_error("--pts", path, "a readable points file (Lx Ly Lz, then x y z lines)");
  double x, y, z;
  while (in >> x >> y >> z) soil.particles.add(pipedem::Vec3(x, y, z), radius_m, density_kgm3);
  return lx;
}

/// The same kind of state built here: n x n x 2n spheres on a cubic lattice of spacing 2.2 r with
/// horizontal jitter +-0.09 r (our generator, not Python's, so not the same jitter). Returns the side.
inline double make_lattice(Soil& soil, int n, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.09 * radius_m, 0.09 * radius_m);
  const double a = 2.2 * radius_m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 2 * n; ++k)
        soil.particles.add(pipedem::Vec3(a * (i + 0.5) + jitter(rng), a * (j + 0.5) + jitter(rng), a * (k + 0.5)),
                           radius_m, density_kgm3);
  return a * n;
}

inline double contacts_per_particle(const Soil& soil) {
  return 2.0 * static_cast<double>(soil.touching_pairs()) / static_cast<double>(soil.particles.size());
}

}  // namespace settle
