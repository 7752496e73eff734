// The four contact searches give the same pairs as brute force (the oracle, as nanoflann's own tests).
#include <doctest/doctest.h>

#include <pipedem/pipedem.hpp>

#include <random>

namespace search_test {
using namespace pipedem;

// n spheres (2e4 for the release pass), radii uniform in [0.1, 0.5] mm (1:5), in a cube of 20 mm
// (for 2e4; the same density for fewer), and 300 more whose centres sit exactly on the planes of
// the cell grid (multiples of the cell side from the lowest centre).
dem::ParticleSet cloud(double margin, int n) {
  dem::ParticleSet p;
  std::mt19937 rng(42);
  const double side = 0.02 * std::cbrt(n / 20000.0);
  std::uniform_real_distribution<double> pos(0.0, side), rad(1e-4, 5e-4);
  p.add_with_mass(Vec3(0, 0, 0), 5e-4, 1.0);  // fixes the grid origin and the largest radius
  for (int k = 0; k < n; ++k) p.add_with_mass(Vec3(pos(rng), pos(rng), pos(rng)), rad(rng), 1.0);
  const double cell_side = 2 * 5e-4 + margin;
  std::uniform_int_distribution<int> cell(0, static_cast<int>(side / cell_side) - 1);
  for (int k = 0; k < 300; ++k)
    p.add_with_mass(Vec3(cell(rng) * cell_side, cell(rng) * cell_side, k % 2 ? cell(rng) * cell_side : pos(rng)),
                    rad(rng), 1.0);
  // near both ends of the periodic axis x = [0, side): pairs only through the minimum image
  for (int k = 0; k < 50; ++k) {
    p.add_with_mass(Vec3(1e-5 * k, pos(rng), pos(rng)), rad(rng), 1.0);
    p.add_with_mass(Vec3(side - 1e-5 * k - 1e-9, pos(rng), pos(rng)), rad(rng), 1.0);
  }
  return p;
}

template <class S>
std::vector<search::CandidatePair> pairs_of(S s, const dem::ParticleSet& p, const search::SearchDomain& d, double margin) {
  std::vector<search::CandidatePair> out;
  s.find_pairs(p, d, margin, out);
  search::sort_pairs(out);
  return out;
}

void same_pairs_as_brute_force(int n) {
  const double side = 0.02 * std::cbrt(n / 20000.0);
  for (double margin : {0.0, 1e-4}) {
    for (bool periodic : {false, true}) {
      CAPTURE(margin);
      CAPTURE(periodic);
      const auto p = cloud(margin, n);
      search::SearchDomain d;
      if (periodic) d = {0, 0.0, side};
      const auto ref = pairs_of(search::BruteForce{}, p, d, margin);
      CHECK(ref.size() > static_cast<std::size_t>(n));
      CHECK(pairs_of(search::CellGrid{}, p, d, margin) == ref);
      CHECK(pairs_of(search::VerletCells{}, p, d, margin) == ref);
      CHECK(pairs_of(search::KdTree{}, p, d, margin) == ref);
      if (periodic) {  // some pairs exist only across the boundary
        std::size_t across = 0;
        for (const auto& q : ref) across += std::abs(p.position_m(0, q.i) - p.position_m(0, q.j)) > side / 2;
        CHECK(across > 10);
      }
    }
  }
}

TEST_CASE("brute force, cell grid, Verlet cells and kd-tree find the same pairs among 2e4 spheres" *
          doctest::test_suite("slow")) {
  same_pairs_as_brute_force(20000);
}

TEST_CASE("the same check among 3,000 spheres (for the sanitizer pass)") { same_pairs_as_brute_force(3000); }

TEST_CASE("a periodic axis only two cells long: every pair once") {
  dem::ParticleSet p;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(0.0, 2.5e-3), yz(0.0, 0.02), rad(1e-4, 5e-4);
  for (int k = 0; k < 2500; ++k) p.add_with_mass(Vec3(x(rng), yz(rng), yz(rng)), rad(rng), 1.0);
  const search::SearchDomain d{0, 0.0, 2.5e-3};
  const auto ref = pairs_of(search::BruteForce{}, p, d, 0.0);
  CHECK(ref.size() > 2500);
  CHECK(pairs_of(search::CellGrid{}, p, d, 0.0) == ref);
  CHECK(pairs_of(search::KdTree{}, p, d, 0.0) == ref);
}

TEST_CASE("a scattered cloud: the grid enlarges its cells instead of allocating a huge grid") {
  dem::ParticleSet p;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) p.add_with_mass(Vec3(u(rng), u(rng), u(rng)) * 1e-2, 1e-4, 1.0);
  for (int k = 0; k < 500; ++k) p.add_with_mass(Vec3(100 + u(rng) * 1e-2, 50, u(rng) * 1e-2), 1e-4, 1.0);
  search::CellGrid grid;
  std::vector<search::CandidatePair> out;
  grid.find_pairs(p, {}, 0.0, out);
  search::sort_pairs(out);
  CHECK(grid.cell_count() <= 2 * p.size() + 27);
  CHECK(out == pairs_of(search::BruteForce{}, p, {}, 0.0));
}
}  // namespace search_test
