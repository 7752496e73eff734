// Checkpoints: a dense sheared scene with sliding contacts and a plastic pipe, restarted from a
// checkpoint taken between two pair-list rebuilds, reproduces the uninterrupted run bit for bit.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <pipedem/pipedem.hpp>

namespace checkpoint_test {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
using Soil = dem::Soil<Law, contact::IwashitaOdaRolling, integrate::LocalDamping<>>;
using Pipe = beam::Pipe<beam::EulerBernoulli, beam::BilinearSteel, beam::Corotational, beam::Newmark>;
using Sim = Simulator<Soil, Pipe, ground::StrikeSlip>;

constexpr double r = 0.005, lx = 0.2, ly = 0.08, lz = 0.08, pipe_d = 0.02;

/// Grains on a jittered lattice just touching each other (dense from the first step), none inside
/// the pipe; a strike-slip fault at mid-length shears them at 0.5 m/s; a thin steel-like pipe with a
/// low yield stress (it yields within a few hundred steps) lies across the fault with fixed ends.
Sim scene(double ground_start_s = 0.0) {
  Soil soil;
  soil.law = {.normal_stiffness_npm = 1e4, .tangential_stiffness_npm = 5e3, .normal_damping_nspm = 0.05, .friction_coefficient = 0.3};
  soil.rolling = {.rolling_stiffness_nm_per_rad = 1e-3, .coefficient = 0.1};
  soil.integrator.coefficient = 0.1;
  soil.warn = [](const std::string&) {};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05 * r, 0.05 * r);
  const double a = 2.0 * r * 1.001;
  for (int i = 0; i < static_cast<int>(lx / a); ++i)
    for (int j = 0; j < static_cast<int>(ly / a); ++j)
      for (int k = 0; k < static_cast<int>(lz / a); ++k) {
        const Vec3 x(a * (i + 0.5) + jitter(rng), -0.5 * ly + a * (j + 0.5) + jitter(rng), a * (k + 0.5));
        if (std::hypot(x.y(), x.z() - 0.5 * lz) < 0.5 * pipe_d + r) continue;
        soil.particles.add(x, r, 2500);
      }
  Sim sim(soil);
  sim.set_ground(ground::StrikeSlip{0.5 * lx, 90.0, ground::Ramp{0.5, 0.02, ground_start_s}, ground::MovingBlock::both}, Vec3(0, -0.5 * ly, 0),
                 Vec3(lx, 0.5 * ly, lz + 0.02), 0b011111);
  const beam::BilinearSteel steel{.young_modulus_pa = 2e9, .tangent_modulus_pa = 2e7, .yield_tension_pa = 2e6, .yield_compression_pa = -2e6,
                                  .density_kgm3 = 2000};
  const auto model = beam::Model::straight(Vec3(0, 0, 0.5 * lz), Vec3(lx, 0, 0.5 * lz), 10,
                                           beam::AnnularSection::from_diameters(pipe_d, pipe_d - 0.002),
                                           beam::LinearElastic{steel.young_modulus_pa, 0.3, steel.density_kgm3});
  Sim::Setup setup{model, steel, beam::Newmark{0.5, 0.25, 0.0, 1e-4}, {PipeEnd::fixed, PipeEnd::fixed}, soil.law, soil.rolling};
  setup.beam_every = 7;  // so that the checkpoint falls between two pipe steps too
  sim.set_pipe(setup);
  sim.prepare();
  return sim;
}

double largest_plastic_strain(const Sim& s) {
  double most = 0;
  for (std::size_t e = 0; e < s.pipe().model().elements.size(); ++e)
    for (const auto& sec : s.pipe().element(e).sections())
      for (const auto& f : sec.committed()) most = std::max(most, std::abs(f.plastic_strain));
  return most;
}

TEST_CASE("a checkpoint between two rebuilds restarts a sheared scene with a plastic pipe bit for bit") {
  const std::size_t first = 500, total = 900;
  auto reference = scene();
  for (std::size_t k = 0; k < first; ++k) reference.step();
  const auto rebuilds_at_checkpoint = reference.soil.rebuild_count();
  const auto path = std::filesystem::temp_directory_path() / "pipedem_checkpoint_test.bin";
  reference.save_checkpoint(path);
  reference.step();
  // the checkpoint lies between two rebuilds: the next step kept the pair list
  REQUIRE(reference.soil.rebuild_count() == rebuilds_at_checkpoint);
  for (std::size_t k = first + 1; k < total; ++k) reference.step();
  CHECK(reference.soil.rebuild_count() > rebuilds_at_checkpoint + 2);  // the restart crosses rebuilds

  auto restarted = scene();  // the same code builds the same scene; the file brings the state
  restarted.load_checkpoint(path);
  CHECK(restarted.soil.step_count() == first);
  for (std::size_t k = first; k < total; ++k) restarted.step();

  // what the scene went through: sliding contacts, a yielded pipe, a moving ground
  std::size_t sliding = 0;
  const auto& contacts = reference.soil.particle_contacts();
  for (std::size_t q = 0; q < contacts.size(); ++q)
    sliding += contacts.history[q].spring_m.norm() * reference.soil.law.tangential_stiffness_npm > 1e-12;
  CHECK(sliding > 100);
  const double plastic = largest_plastic_strain(reference);
  CAPTURE(plastic);
  CHECK(plastic > 1e-4);
  CHECK(reference.ground_amount_m() > 0.005);

  // bit for bit: every particle, every pipe degree of freedom, the plastic history
  const auto& a = reference.soil.particles;
  const auto& b = restarted.soil.particles;
  REQUIRE(a.size() == b.size());
  CHECK(a.id == b.id);
  CHECK((a.position_m.array() == b.position_m.array()).all());
  CHECK((a.velocity_mps.array() == b.velocity_mps.array()).all());
  CHECK((a.spin_radps.array() == b.spin_radps.array()).all());
  CHECK((reference.pipe().displacements().array() == restarted.pipe().displacements().array()).all());
  CHECK((reference.pipe().velocities().array() == restarted.pipe().velocities().array()).all());
  CHECK(largest_plastic_strain(restarted) == plastic);
  CHECK(restarted.soil.rebuild_count() == reference.soil.rebuild_count());
  std::filesystem::remove(path);
}

TEST_CASE("a ground started during the run, by start_ground_at, moves as one built with that start, also after a checkpoint") {
  const double dt = scene().soil.dt_s();
  const double start = 200.5 * dt;  // between two steps
  const std::size_t decided = 150, saved = 250, total = 700;
  auto built = scene(start);  // the independent route: the start given at construction
  for (std::size_t k = 0; k < total; ++k) built.step();
  CHECK(built.ground_amount_m() > 0.004);

  auto late = scene(1.0);  // the ground still until a start is chosen
  for (std::size_t k = 0; k < decided; ++k) late.step();
  CHECK(late.ground_amount_m() == 0.0);
  CHECK_THROWS_AS(late.start_ground_at(late.time_s() - dt), input_error);  // not in the past
  late.start_ground_at(start);
  CHECK(late.ground().duration_s() == doctest::Approx(start + 0.02 / 0.5));
  for (std::size_t k = decided; k < saved; ++k) late.step();
  CHECK_THROWS_AS(late.start_ground_at(late.time_s()), input_error);  // the ground has started
  const auto path = std::filesystem::temp_directory_path() / "pipedem_checkpoint_late_start.bin";
  late.save_checkpoint(path);
  auto resumed = scene(1.0);  // built with the far start; the checkpoint brings the chosen one
  resumed.load_checkpoint(path);
  for (std::size_t k = saved; k < total; ++k) resumed.step();
  std::filesystem::remove(path);

  // the +x end, held to the +x block, has moved by half the offset along y (MovingBlock::both)
  const auto& m = resumed.pipe().model();
  const auto last_y = Eigen::Index(6 * (m.nodes() - 1) + 1);
  CHECK(std::abs(resumed.pipe().displacements()[last_y]) == doctest::Approx(0.5 * 0.5 * (resumed.pipe().time_s() - start)).epsilon(1e-9));
  CHECK((built.soil.particles.position_m.array() == resumed.soil.particles.position_m.array()).all());
  CHECK((built.pipe().displacements().array() == resumed.pipe().displacements().array()).all());
}

TEST_CASE("a checkpoint of another scene type, or a damaged one, is refused naming the file") {
  auto sim = scene();
  const auto path = std::filesystem::temp_directory_path() / "pipedem_checkpoint_other.bin";
  {
    std::ofstream f(path, std::ios::binary);
    f << Sim::checkpoint_kind << "\n";
    const std::int64_t n = 5;
    f.write(reinterpret_cast<const char*>(&n), sizeof n);
    f << "other";
  }
  CHECK_THROWS_AS(sim.load_checkpoint(path), input_error);
  {
    std::ofstream f(path, std::ios::binary);
    f << "not a checkpoint\n";
  }
  CHECK_THROWS_AS(sim.load_checkpoint(path), input_error);
  // a true checkpoint cut short
  sim.save_checkpoint(path);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  auto other = scene();
  try {
    other.load_checkpoint(path);
    FAIL("a truncated checkpoint was read");
  } catch (const input_error& e) {
    CHECK(std::string(e.what()).find(path.string()) != std::string::npos);
  }
  std::filesystem::remove(path);
}
}  // namespace checkpoint_test
