// A pipe's start handed on with its bed (coupling/pipe_start.hpp): a scene built on a bed's
// packing, with the pipe bent as the bed left it and its contacts' springs, goes on as the scene
// it came from; without the pipe contacts' springs it moves. The file's reader refuses a malformed
// file, naming the line.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <pipedem/pipedem.hpp>

namespace pipe_start_test {
using namespace pipedem;
using Law = contact::LinearSpringDashpot;
using Soil = dem::Soil<Law, contact::YadeRolling, integrate::LocalDamping<>>;
using Pipe = beam::Pipe<beam::EulerBernoulli, beam::LinearElastic, beam::SmallDisplacement, beam::Newmark>;
using Sim = Simulator<Soil, Pipe, ground::Still>;

const Vec3 lo(0, -0.04, 0), hi(0.2, 0.04, 0.14);
constexpr double pipe_z = 0.035, pipe_d = 0.03;
const beam::LinearElastic soft{2e8, 0.4, 1000.0};  // soft enough that the bed bends it visibly

Soil make_soil() {
  Soil soil;
  soil.law = {.normal_stiffness_npm = 2e4, .tangential_stiffness_npm = 5e3, .friction_coefficient = 0.5, .no_tension = true};
  soil.rolling = {.stiffness_coefficient = 1.0, .moment_coefficient = 0.1};
  soil.integrator.coefficient = 0.3;
  soil.warn = [](const std::string&) {};
  return soil;
}

/// The pipe along x at pipe_z, its ends fixed to the end walls, the grains' law at its surface; its
/// start as given.
Sim scene(Soil soil, const coupling::PipeStart& start) {
  Sim sim(std::move(soil));
  sim.set_ground({}, lo, hi);
  const auto model = beam::Model::straight(Vec3(lo.x(), 0, pipe_z), Vec3(hi.x(), 0, pipe_z), 8,
                                           beam::AnnularSection::from_diameters(pipe_d, pipe_d - 0.004), soft);
  Sim::Setup setup{model, soft, beam::Newmark{0.5, 0.25, 0.0, 1e-4}, {PipeEnd::fixed, PipeEnd::fixed}, sim.soil.law, sim.soil.rolling};
  setup.beam_every = 1;
  setup.start = start;
  sim.set_pipe(setup);
  sim.prepare();
  return sim;
}

/// The largest distance between a's particle of each id and b's of id row_of_id[id] [m].
double largest_gap(const Soil& a, const Soil& b, const std::vector<id_t>& row_of_id) {
  double gap = 0.0;
  for (std::size_t k = 0; k < a.particles.size(); ++k)
    gap = std::max(gap, (a.particles.position_m.col(static_cast<Eigen::Index>(k)) -
                         b.particles.position_m.col(static_cast<Eigen::Index>(b.index_of(row_of_id[a.particles.id[k]]))))
                            .norm());
  return gap;
}

// slow: 1.5 s of settling, 100 s under the sanitizers (the next case adopts springs there too)
TEST_CASE("a bed handed on with its pipe's shape and its pipe contacts' springs goes on as the scene it came from" *
          doctest::test_suite("slow")) {
  // The reference is the scene itself going on from where its bed came to rest on the pipe (its
  // grains and pipe still moving a little: ~1e-5 m/s at most, which the scenes handed on lack).
  Soil poured = make_soil();
  dem::CloudSettings cloud{.lo_m = Vec3(lo.x(), lo.y(), pipe_z + 0.5 * pipe_d + 0.006), .hi_m = hi, .solid_fraction = 0.2, .seed = 7};
  dem::random_cloud(poured.particles, dem::SizeDistribution::uniform_diameter(0.008, 0.012), cloud);
  Sim original = scene(std::move(poured), {});
  const auto rest = dem::settle(original.soil, {.max_time_s = 1.5, .kinetic_energy_ratio = 1e-5, .unbalanced_force_ratio = 1e-3, .min_time_s = 0.2},
                                [&] { original.step(); });
  const auto [ke, unbalanced] = dem::rest_ratios(original.soil);
  MESSAGE("the bed on the pipe after ", rest.time_s, " s (", rest.steps, " steps), ", original.soil.particles.size(), " grains: kinetic energy ratio ",
          ke, ", unbalanced force ratio ", unbalanced);
  REQUIRE(ke < 1e-4);  // at rest as examples::bed_in takes it
  REQUIRE(unbalanced < 0.02);
  const coupling::PipeStart start{original.pipe().displacements(), original.pipe_contacts().springs()};
  REQUIRE(start.contact_springs.size() >= 10);  // grains resting on the pipe by friction
  REQUIRE(start.displacements.cwiseAbs().maxCoeff() > 1e-7);

  // through the files, as an example's --packing reads them: particles renumbered by row
  const std::string packing_path = "pipe_start_packing.txt";
  dem::save_packing(packing_path, original.soil.particles, lo, hi, original.soil.contact_springs());
  coupling::save_pipe_start(coupling::pipe_start_path(packing_path), start, original.soil.particles);
  const dem::Packing packing = dem::load_packing(packing_path);
  std::vector<id_t> row_of_id(*std::max_element(original.soil.particles.id.begin(), original.soil.particles.id.end()) + 1);
  for (std::size_t k = 0; k < original.soil.particles.size(); ++k) row_of_id[original.soil.particles.id[k]] = static_cast<id_t>(k);
  const auto read = coupling::load_pipe_start(coupling::pipe_start_path(packing_path), 9, packing.particles.size());
  std::remove(packing_path.c_str());
  std::remove(coupling::pipe_start_path(packing_path).c_str());
  REQUIRE(read);
  CHECK(read->contact_springs.size() == start.contact_springs.size());
  CHECK((read->displacements.array() == start.displacements.array()).all());

  const auto handed_on = [&](const coupling::PipeStart& s) {
    Soil soil = make_soil();
    soil.particles = packing.particles;
    soil.adopt_contact_springs(packing.springs);
    return scene(std::move(soil), s);
  };
  Sim with = handed_on(*read), without = handed_on({read->displacements, {}});
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) original.step(), with.step(), without.step();
  const double gap_with = largest_gap(original.soil, with.soil, row_of_id);
  const double gap_without = largest_gap(original.soil, without.soil, row_of_id);
  const double pipe_with = (original.pipe().displacements() - with.pipe().displacements()).cwiseAbs().maxCoeff();
  const double pipe_without = (original.pipe().displacements() - without.pipe().displacements()).cwiseAbs().maxCoeff();
  MESSAGE("after ", steps, " steps, the largest distance from the scene's own grains: with the pipe contacts' springs ", gap_with,
          " m, without them ", gap_without, " m; the pipe's largest difference ", pipe_with, " against ", pipe_without);
  CHECK(gap_with < 1e-2 * gap_without);
  CHECK(pipe_with < 1e-2 * pipe_without);
  CHECK(gap_without > 1e-7);  // the control: the pipe contacts' springs matter in this bed
}

TEST_CASE("a pipe start's file: version 1 reads without springs; a malformed file is refused naming its line") {
  const std::string path = "pipe_start_malformed.txt";
  const auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  const std::string nodes = "nodes 2\n0 0 0 0 0 0\n0 -1e-5 0 0 0 0\n";
  CHECK_FALSE(coupling::load_pipe_start("no_such_pipe_start.txt", 2, 10));
  write("pipedem-pipe-shape 1\n" + nodes);
  const auto v1 = coupling::load_pipe_start(path, 2, 10);
  REQUIRE(v1);
  CHECK(v1->displacements[7] == -1e-5);
  CHECK(v1->contact_springs.empty());
  write("pipedem-pipe-shape 2\n" + nodes + "pipe_contacts 1\n3 0 1e-6 0 0 0 0 2e-3\n");
  const auto v2 = coupling::load_pipe_start(path, 2, 10);
  REQUIRE(v2);
  REQUIRE(v2->contact_springs.size() == 1);
  CHECK(v2->contact_springs[0].particle == 3);
  CHECK(v2->contact_springs[0].rolling_rad.z() == 2e-3);
  const auto refused = [&](const std::string& text, const std::string& line) {
    write(text);
    bool named = false;
    try {
      coupling::load_pipe_start(path, 2, 10);
    } catch (const input_error& e) {
      named = std::string(e.what()).find(path + " line " + line) != std::string::npos;
    }
    return named;
  };
  CHECK(refused("pipedem-packing 2\n" + nodes, "1"));                                              // another file
  CHECK(refused("pipedem-pipe-shape 2\nnodes 3\n0 0 0 0 0 0\n", "2"));                           // another pipe
  CHECK(refused("pipedem-pipe-shape 2\nnodes 2\n0 0 0 0 0 0\n0 0 nan 0 0 0\n", "4"));            // not finite
  CHECK(refused("pipedem-pipe-shape 2\nnodes 2\n0 0 0 0 0 0\n", "4"));                           // a node short
  CHECK(refused("pipedem-pipe-shape 2\n" + nodes + "pipe_contacts 2\n3 0 0 0 0 0 0 0\n", "7"));  // a contact short
  CHECK(refused("pipedem-pipe-shape 2\n" + nodes + "pipe_contacts 1\n10 0 0 0 0 0 0 0\n", "6")); // no such particle
  CHECK(refused("pipedem-pipe-shape 2\n" + nodes + "pipe_contacts 1\n3 0 0 0\n", "6"));          // numbers missing
  std::remove(path.c_str());

  // a spring on an element the pipe does not have, or twice on one pair, is refused at set-up
  Soil soil = make_soil();
  soil.particles.add(Vec3(0.1, 0, pipe_z + 0.5 * pipe_d + 0.005), 0.005, 2500);
  CHECK_THROWS_AS(scene(soil, {{}, {{0, 8, Vec3::Zero(), Vec3::Zero()}}}), input_error);
  CHECK_THROWS_AS(scene(soil, {{}, {{0, 3, Vec3::Zero(), Vec3::Zero()}, {0, 3, Vec3::Zero(), Vec3::Zero()}}}), input_error);
  CHECK_NOTHROW(scene(soil, {{}, {{0, 3, Vec3::Zero(), Vec3::Zero()}}}));
}

}  // namespace pipe_start_test
