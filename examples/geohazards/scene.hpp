#pragma once
// The geohazards example's scene: its options, paper 003's sandbox and silty sand, the DEM soil
// standing for it, and the packing poured into the sandbox (main.cpp) or a triaxial cell
// (triaxial.hpp).
#include <cstdio>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "../common/checkpoints.hpp"
#include "../common/cli.hpp"

namespace geohazards {
using namespace pipedem;
using Law = contact::CundallStrack;
using Rolling = contact::YadeRolling;
using Soil = dem::Soil<Law, Rolling, integrate::LocalDamping<>, search::VerletCells, contact::CohesiveBond>;
using Pipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::Corotational, beam::Newmark>;

struct Options {
  double width_m = 0.15, d_min_m = 0.012, d_max_m = 0.018, uplift_m = 0.1, speed_mps = 0.5;
  /// normal and shear bond strength over min(r)^2 [Pa], with rolling_moment calibrated for the
  /// silty sand's c (docs/geohazards.md: c 1216 Pa, phi 35.2 deg in triaxial compression)
  double bond_strength_pa = 1.4e5;
  double dt_fraction = 0.2;
  /// time before the hazard starts [s]: the loaded packing collapses and comes to rest, the bonds
  /// form, the pipe's contacts settle; unless given, 0.2 s (the landslide: 0.15 s)
  double settle_s = 0.2;
  bool settle_given = false;
  double bond_at_s = -1.0;  ///< when the bonds form [s]; unless given (< 0), 0.1 s for the landslide, half the settling otherwise
  double hold_s = 0.0;    ///< time the run goes on after the ground stops [s]; unless given, 0.1 s for a settlement, 0 otherwise
  bool hold_given = false;
  double deposition_friction_deg = 35.0;  ///< grain friction while the packing is poured [deg] (rolling resistance off below 35)
  int beam_every = 0;  ///< DEM steps per pipe step; 0: automatic
  unsigned seed = 3;   ///< of the random cloud the packing is poured from (another seed, another packing)
  std::string packing, out = "out/geohazards", hazard = "uplift";
  examples::CheckpointOptions checkpoints;
  bool check = false, check_error = false;
  bool dry_run = false;  ///< print the parameters, once checked, and stop before the pour
  double grain_modulus_pa = 5.0e7;  ///< Cundall-Strack E of the grains [Pa]
  double rolling_moment = 0.3;       ///< eta_r of Yade's rolling resistance, for the silty sand's phi (paper 004's dense sand: 1)
  /// --triaxial: the soil in drained triaxial compression instead of a hazard (triaxial.hpp)
  bool triaxial = false;
  std::vector<double> confining_pa{1000.0, 2500.0, 5000.0};  ///< one test each [Pa]
  double sample_width_m = 0.2, strain_rate_ps = 0.2, axial_strain = 0.1;
};

// paper 003's sandbox and silty sand (phi 34.6 deg, c 1210 Pa, bulk density 1631 kg/m^3); its
// table 1 (the pipe) is empty in our text: DN50 UPVC, D 50 mm, wall 2.4 mm, E 3.0 GPa, 1400 kg/m^3
// (REFERENCES.md)
constexpr double box_length = 1.5, soil_height = 0.5, pipe_z = 0.2, fault_x = 1.0, bulk_density = 1631.0;
constexpr double slide_burial = 0.07;  // paper 003's landslide test: the pipe's axis 70 mm below the surface

/// The height of the ground the hazard needs: the landslide test's is cut down to its burial.
inline double ground_height(const Options& o) { return o.hazard == "landslide" ? pipe_z + slide_burial : soil_height; }
constexpr double pipe_d = 0.050, pipe_t = 0.0024, pipe_e = 3.0e9, pipe_density = 1400.0;
// not from the paper (it modelled the soil by SPH and springs, not DEM): Cundall-Strack E 50 MPa,
// K_T/K_N 0.7, phi_micro 35 deg and Yade's rolling stiffness beta_r 0.15 as paper 004's dense sand,
// its moment coefficient and the bonds calibrated to the silty sand (Options); pipe-grain friction
// tan(0.6 phi) (ALA's coating factor for a smooth pipe)
constexpr double stiffness_ratio = 0.7, phi_micro = 35.0, phi_soil = 34.6, cohesion_pa = 1210.0;
constexpr double gauge_spacing = 0.15;  // crown gauges S1 ... S11 every 0.15 m from the left end

inline Soil make_soil(const Options& o) {
  Soil soil;
  soil.law = {o.grain_modulus_pa, stiffness_ratio, phi_micro};
  Law smooth = soil.law;
  smooth.friction_angle_deg = 0.0;  // acrylic walls
  soil.wall_law = smooth;
  soil.rolling = {.stiffness_coefficient = 0.15, .moment_coefficient = o.rolling_moment};
  // normal and shear bond strength over min(r)^2; with eta_r 0.3 the defaults give, in triaxial
  // compression (--triaxial), the silty sand's c and phi (paper 004's eta_r 1 and bonds of 10 kPa
  // gave 327 Pa and 40 deg; docs/geohazards.md)
  soil.cohesion = {.normal_strength_pa = o.bond_strength_pa, .shear_strength_pa = o.bond_strength_pa};
  soil.integrator.coefficient = 0.2;
  soil.warn = [](const std::string& s) { std::printf("note: %s\n", s.c_str()); };
  return soil;
}

/// \brief How pour() deposits a ground or a triaxial sample: for every hazard and the triaxial
/// sample as for the landslide since its run-time change, to keep the default runs within 5 minutes
/// on 2 cores (the uplift's pour 3x shorter; docs/geohazards.md). Before, the other hazards took 0.2
/// of the stable step, a cloud sized for a settled solid fraction of 0.6, and a rest at a kinetic
/// energy ratio of 1e-5 and an unbalanced force of 0.05:
/// - 0.4 of the stable step: a deposition needs stability, not accuracy (the landslide's porosity
///   0.507 against 0.504);
/// - a cloud sized for a settled solid fraction of 0.55 (the packing still overfills the box: the
///   grains above the ground's height are removed);
/// - at rest at a kinetic energy ratio of 1e-3 and an unbalanced force of 0.15. The last motions
///   would not survive the run anyway: loaded into the run's stiffer contacts the packing jumps
///   apart (rms speed 0.18 m/s at 0.05 s) and collapses, which the hazard's settling waits out.
struct PourSettings {
  double step_fraction = 0.4;      ///< of the stable step
  double settled_fraction = 0.55;  ///< the solid fraction the cloud's height is sized for
  double kinetic_energy_ratio = 1e-3, unbalanced_force_ratio = 0.15;  ///< at rest (dem::SettleCriteria)
};

/// Random cloud, deposition under gravity into the box [lo, hi] (walls on five sides, open at
/// the top; hi.z the ground's height): local damping 0.7, no bonds yet, the grains 25x softer so
/// that the step is 5x longer (the overlaps at rest reach about 2 % of a radius at the floor); the
/// rest as PourSettings. `soil` (as make_soil made it) is left at rest, grains above the
/// height not yet removed; the pour's checkpoints are returned, for the caller to remove (done())
/// once what it builds from the pour is saved.
inline examples::PourCheckpoints<Soil> pour(Soil& soil, const Options& o, const Vec3& lo, const Vec3& hi) {
  const PourSettings settings;
  soil.integrator.coefficient = 0.7;
  soil.law.young_modulus_pa /= 25.0;
  soil.wall_law->young_modulus_pa /= 25.0;
  soil.law.friction_angle_deg = o.deposition_friction_deg;
  if (o.deposition_friction_deg < phi_micro) soil.rolling = {};
  soil.time_step.recommended_fraction = settings.step_fraction;
  const double cloud_fraction = 0.33;
  const Vec3 cloud_hi(hi.x(), hi.y(), hi.z() * settings.settled_fraction / cloud_fraction);
  soil.walls = walls::box(lo, cloud_hi, 0b011111);
  dem::CloudSettings cloud{.lo_m = lo, .hi_m = cloud_hi, .solid_fraction = cloud_fraction, .density_kgm3 = 2650.0, .seed = o.seed};
  const auto c = dem::random_cloud(soil.particles, dem::SizeDistribution::uniform_diameter(o.d_min_m, o.d_max_m), cloud);
  std::printf("packing: %zu grains of %.0f-%.0f mm in a cloud of %.2f x %.2f x %.2f m\n", c.placed, 1e3 * o.d_min_m, 1e3 * o.d_max_m,
              hi.x() - lo.x(), hi.y() - lo.y(), cloud_hi.z());
  examples::PourCheckpoints checkpoints(soil, o.checkpoints, examples::pour_checkpoint_path(o.out));
  auto report = examples::settle_progress(0.05);
  const auto r = dem::settle(soil,
                             {.max_time_s = 2.0, .kinetic_energy_ratio = settings.kinetic_energy_ratio,
                              .unbalanced_force_ratio = settings.unbalanced_force_ratio, .min_time_s = 0.3},
                             [&] { soil.step(); }, [&](const dem::SettleReport& s) { report(s), checkpoints.observe(s); }, checkpoints.from());
  checkpoints.save_if_stopped(r, "while the packing was built");
  std::printf("\n  deposited in %.2f s (%zu steps of %.3g s)%s\n", r.time_s, r.steps, soil.dt_s(), r.converged ? "" : " (not fully at rest)");
  return checkpoints;
}

/// The grains' density chosen so that the bulk density is the silty sand's (REFERENCES.md: 1631 /
/// (1 - porosity)) at the porosity `n`; velocities zeroed. Returns the grain density [kg/m^3].
inline double to_bulk_density(dem::ParticleSet& p, double n) {
  const double scale = bulk_density / (1.0 - n) / 2650.0;
  p.mass_kg *= scale;
  p.inertia_kgm2 *= scale;
  p.velocity_mps.setZero();
  p.spin_radps.setZero();
  return 2650.0 * scale;
}

/// The sandbox's ground poured (pour), the grains above its height and inside the pipe's volume
/// removed, brought to the bulk density by the porosity below the pipe; saved to out/packing.txt.
inline dem::Packing build_packing(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const double height = ground_height(o);
  const Vec3 lo(0, -0.5 * o.width_m, 0), hi(box_length, 0.5 * o.width_m, height);
  Soil soil = make_soil(o);
  const auto checkpoints = pour(soil, o, lo, hi);
  const double coordination = dem::coordination_number(soil);  // the poured bed's, before the cuts
  auto& p = soil.particles;
  p.erase_if([&](index_t i) { return p.position_m(2, i) > height; });
  dem::remove_inside(p, {Vec3(0, 0, pipe_z), Vec3(1, 0, pipe_z), 0.5 * pipe_d});
  const double n = dem::porosity(p, Vec3(0.05, lo.y(), 0.01), Vec3(box_length - 0.05, hi.y(), pipe_z - 0.5 * pipe_d - 0.01));
  const double grain_density = to_bulk_density(p, n);
  std::printf("  ground: %zu grains, porosity %.3f below the pipe, coordination %.2f (poured bed), grain density %.0f kg/m^3 for a bulk "
              "density of %.0f, %.0f s\n",
              p.size(), n, coordination, grain_density, bulk_density, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  dem::save_packing(o.out + "/packing.txt", p, lo, hi);
  checkpoints.done();
  return dem::load_packing(o.out + "/packing.txt");  // as a run with --packing reads it: the same bits either way
}

}  // namespace geohazards
