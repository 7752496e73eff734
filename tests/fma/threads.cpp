// Built with FMA (x86-64-v3): the compiler fuses products into sums wherever it can, and a pair that
// two threads share goes another way into its particles' sums than the pairs each thread owns. The
// same bits for 1, 2 and 3 threads must survive that (dem/soil.hpp, round_here in core/types.hpp).
#include <doctest/doctest.h>

#include <omp.h>

#include "../support/scenes.hpp"

#if !defined(__FMA__) && !defined(__aarch64__)
#error "test_fma is built with FMA (PIPEDEM_FMA_FLAGS); without it, it tests nothing new"
#endif

namespace fma_test {
using namespace pipedem;

using test::same_bits;

/// 1, 2 and 3 threads, `steps` steps of two lattices of 12 x 12 x 24 spheres falling into a box.
template <class SoilT, class Configure>
void check_same_bits(Configure configure, int steps) {
  auto run = [&](int threads, int& used, std::size_t& rebuilds) {
    omp_set_num_threads(threads);
    SoilT soil;
    configure(soil);
    soil.time_step.time_step_s = 2e-5;
    soil.warn = [](const std::string&) {};
    soil.search.skin = 5e-4;
    test::lattice(soil, 12, 4e-3, 5e-3);
    test::lattice(soil, 12, 4e-3, 5e-3, 2);
    for (index_t i = soil.particles.size() / 2; i < soil.particles.size(); ++i) soil.particles.position_m(2, i) += 0.25;
    test::random_velocities(soil, 0.3, 3);  // collisions across every thread's boundary
    soil.walls = walls::box(Vec3::Zero(), Vec3(0.14, 0.14, 0.7), 0b011111);
    soil.run(static_cast<std::size_t>(steps));
    used = soil.threads_used();
    rebuilds = soil.rebuild_count();
    return std::array<Mat3X, 3>{test::by_id(soil, soil.particles.position_m), test::by_id(soil, soil.particles.velocity_mps),
                                test::by_id(soil, soil.particles.spin_radps)};
  };
  int used1 = 0, used2 = 0, used3 = 0;
  std::size_t reb1 = 0, reb2 = 0, reb3 = 0;
  const auto one = run(1, used1, reb1);
  const auto two = run(2, used2, reb2);
  const auto three = run(3, used3, reb3);  // a middle thread shares pairs at both its boundaries
  omp_set_num_threads(omp_get_num_procs());
  CHECK(used1 == 1);
  CHECK(used2 == 2);
  CHECK(used3 == 3);
  CHECK(reb1 >= 4);  // the first build and at least 3 rebuilds
  CHECK(reb1 == reb2);
  CHECK(reb1 == reb3);
  for (const auto* other : {&two, &three})
    for (int k = 0; k < 3; ++k) CHECK(same_bits(one[k], (*other)[k]));
}

TEST_CASE("FMA build: 1, 2 and 3 threads give the same bits, linear law without rolling (the peers' physics)") {
  using S = dem::Soil<contact::LinearSpringDashpot, none, integrate::VelocityVerlet, search::VerletCells>;
  check_same_bits<S>([](S& s) {
    s.law = {.normal_stiffness_npm = 5e4, .tangential_stiffness_npm = 1.5e4, .normal_damping_per_mass_ps = 3767,
             .friction_coefficient = 0.5};
  }, 1000);
}

TEST_CASE("FMA build: 1, 2 and 3 threads give the same bits, Yade rolling and local damping") {
  using S = dem::Soil<contact::LinearSpringDashpot, contact::YadeRolling, integrate::LocalDamping<>, search::VerletCells>;
  check_same_bits<S>([](S& s) {
    s.law = {.normal_stiffness_npm = 5e4, .tangential_stiffness_npm = 1.5e4, .normal_damping_per_mass_ps = 3767,
             .friction_coefficient = 0.5, .no_tension = false};
    s.rolling = {.stiffness_coefficient = 0.5, .moment_coefficient = 0.1};
    s.integrator.coefficient = 0.2;
  }, 1000);
}

TEST_CASE("FMA build: 1, 2 and 3 threads give the same bits, Hertz-Mindlin") {
  using S = dem::Soil<contact::HertzMindlin, none, integrate::VelocityVerlet, search::VerletCells>;
  check_same_bits<S>([](S& s) {
    s.law = {.young_modulus_pa = 5e7, .poisson_ratio = 0.25, .restitution = 0.5, .friction_coefficient = 0.5};
  }, 1000);
}

}  // namespace fma_test
