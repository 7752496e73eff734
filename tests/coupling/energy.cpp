// The energy account of a coupled scene (Simulator::energy()): grains falling onto an elastic pipe.
// The soil's and the pipe's accounts each close on their own forces' work. The pipe contacts'
// dissipation is summed from their dashpots' and sliders' work on both sides; what the grains and
// the pipe did on those contacts less what they store is an independent measure of it, and the
// difference is the coupling's own error (the chord against the Hermite shapes, the staggered
// steps).
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

namespace coupled_energy_test {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
using Soil = dem::Soil<Law, none, integrate::VelocityVerlet, search::VerletCells, none, none, dem::TrackEnergy>;
using P = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::SmallDisplacement, beam::Newmark>;

struct Outcome {
  CoupledEnergy e;
  double exchanged_j = 0;  ///< the largest |work of the pipe contacts on the grains| seen
  std::size_t most_contacts = 0;
};

/// 150 grains falling at 0.5 m/s onto a fixed-fixed pipe (D 2 cm, 8 elements) in a box, for 0.15 s.
Outcome drop_on_pipe(const Law& surface, int beam_every, double fraction = 0.2) {
  Soil soil;
  soil.time_step.recommended_fraction = fraction;
  soil.warn = [](const std::string&) {};
  soil.law = {.normal_stiffness_npm = 1e4, .tangential_stiffness_npm = 5e3, .normal_damping_nspm = 0.2, .friction_coefficient = 0.4};
  const double r = 0.005, lx = 0.3, ly = 0.1;
  const Vec3 lo(0, -0.5 * ly, -0.05), hi(lx, 0.5 * ly, 0.15);
  const double a = 2.1 * r;
  for (int k = 0; k < 150; ++k) {
    const int ix = k % 28, iy = (k / 28) % 9, iz = k / (28 * 9);
    soil.particles.add(Vec3(a * (ix + 0.5), -0.5 * ly + a * (iy + 0.5), 0.03 + a * (iz + 0.5)), r, 2500, Vec3(0, 0, -0.5));
  }
  soil.walls = walls::box(lo, hi, 0b011111);
  auto m = beam::Model::straight(Vec3(0, 0, 0), Vec3(lx, 0, 0), 8, beam::AnnularSection::from_diameters(0.02, 0.016),
                                 beam::LinearElastic{2e8, 0.3, 1000});
  Simulator<Soil, P, none> sim(soil);
  sim.set_soil_box(lo, hi);
  PipeSetup<P, Law, none> setup{m, beam::LinearElastic{2e8, 0.3, 1000}, beam::Newmark{}, {PipeEnd::fixed, PipeEnd::fixed}, surface};
  setup.beam_every = beam_every;
  sim.set_pipe(setup);
  sim.prepare();
  Outcome out;
  sim.run_until(0.15, [&](const auto& s) {
    out.most_contacts = std::max(out.most_contacts, s.pipe_contacts().touching());
    out.exchanged_j = std::max(out.exchanged_j, std::abs(s.energy().soil.external_work_j));
  }, 20);
  out.e = sim.energy();
  return out;
}

TEST_CASE("grains on an elastic pipe: soil and pipe accounts close, lossless pipe contacts make almost no energy") {
  const Law lossless{.normal_stiffness_npm = 1e4, .tangential_stiffness_npm = 5e3, .friction_coefficient = 0.0};
  for (const int every : {1, 2, 0}) {  // the pipe every step, every 2, and every beam_every steps as chosen (1 here)
    const auto o = drop_on_pipe(lossless, every);
    const auto& e = o.e;
    MESSAGE("pipe every " << (every ? std::to_string(every) : std::string("auto")) << " steps: " << o.most_contacts << " pipe contacts at most; soil dissipated "
                          << e.soil.dissipated_j() << " J, balance error " << e.soil.balance_error_j() << "; pipe load work " << e.pipe.load_work_j
                          << ", internal " << e.pipe.internal_work_j << ", kinetic " << e.pipe.kinetic_j << ", balance error "
                          << e.pipe.balance_error_j() << "; pipe contacts: largest work exchanged " << o.exchanged_j << ", dissipated "
                          << e.pipe_contacts_dissipated_j() << ", coupling error " << e.coupling_error_j());
    CHECK(o.most_contacts > 0);
    // the soil's error is its tangential springs' (first order in dt: 1.06 % here at 0.2 of the
    // limit, 0.63 % at 0.1; docs/dem.md)
    CHECK(std::abs(e.soil.balance_error_j()) < 0.02 * e.soil.dissipated_j());
    CHECK(std::abs(e.pipe.balance_error_j()) < 1e-6 * std::abs(e.pipe.load_work_j));
    CHECK(e.pipe.internal_work_j > 0.0);
    CHECK(e.pipe_contacts_dissipated_j() == 0.0);  // no dashpot, no friction
    // every step: the contacts see the bent centreline the loads' Hermite shapes imply (0.04 %;
    // against the straight chord it was 3 %); every 2: the pipe answers a beam step late, and the
    // coupling makes energy (11 %, docs/coupling.md)
    CHECK(std::abs(e.coupling_error_j()) < (every == 2 ? 0.2 : 0.01) * o.exchanged_j);
  }
}

TEST_CASE("pipe contacts with a dashpot and friction: the summed dissipation against the work less the stored energy") {
  const Law lossy{.normal_stiffness_npm = 1e4, .tangential_stiffness_npm = 5e3, .normal_damping_nspm = 0.2, .friction_coefficient = 0.5};
  const auto o = drop_on_pipe(lossy, 1);
  const auto& e = o.e;
  const double remainder = e.pipe_contacts_work_j() - (e.pipe_contacts_stored_j - e.pipe_contacts_initial_j);
  MESSAGE("pipe contacts dissipated " << e.pipe_contacts_dissipated_j() << " J (dashpots " << e.pipe_contacts_dashpot_j << ", sliders "
                                      << e.pipe_contacts_friction_j << ") of " << o.exchanged_j << " exchanged; work on them less stored "
                                      << remainder << "; whole balance error " << e.balance_error_j() << " of " << e.dissipated_j());
  CHECK(e.pipe_contacts_dashpot_j > 0.0);
  CHECK(e.pipe_contacts_friction_j > 0.0);
  CHECK(e.pipe_contacts_dissipated_j() > 0.05 * o.exchanged_j);
  CHECK(e.pipe_contacts_dissipated_j() == doctest::Approx(remainder).epsilon(0.05));
  CHECK(std::abs(e.balance_error_j()) < 0.02 * e.dissipated_j());
}
}  // namespace coupled_energy_test
