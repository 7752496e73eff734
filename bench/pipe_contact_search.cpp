// What a pipe costs the contact search: coupling::PipeContacts::rebuild (the particles in the
// pipe's bounding box binned in a grid, each element looking at the cells around it) against the
// soil's own pair search on the same particles (search::CellGrid, what every soil rebuild pays) and
// against a loop over every particle-element pair. N = 1e4 to 1e6 spheres of 1 mm at solid
// fraction 0.3 in a box 8 W long and W x W across; a straight pipe of diameter W / 6 along the box's
// axis in elements one or a tenth of a diameter long (48 or 480 elements). The all-pairs loop also
// checks that the search finds exactly the same candidates.
#include <benchmark/benchmark.h>

#include <pipedem/pipedem.hpp>

#include <random>

namespace {
using namespace pipedem;

constexpr double radius_m = 1e-3, skin_m = 0.1e-3;

struct Scene {
  dem::ParticleSet particles;
  coupling::PipeState pipe;
};

Scene scene(std::size_t n, int elements_per_diameter) {
  const double volume = static_cast<double>(n) * 4.0 / 3.0 * pi * radius_m * radius_m * radius_m / 0.3;
  const double w = std::cbrt(volume / 8.0), l = 8.0 * w, d = w / 6.0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> along(0, l), across(0, w);
  Scene s;
  std::vector<Vec3> x(n);
  for (auto& v : x) v = Vec3(along(rng), across(rng), across(rng));
  s.particles.add_many(x, std::vector<double>(n, radius_m), 2650.0);
  const auto elements = static_cast<index_t>(std::ceil(l / d)) * elements_per_diameter;
  s.pipe.node_position_m.resize(3, elements + 1);
  for (index_t k = 0; k <= elements; ++k) s.pipe.node_position_m.col(k) = Vec3(l * static_cast<double>(k) / static_cast<double>(elements), 0.5 * w, 0.5 * w);
  for (index_t k = 0; k < elements; ++k) s.pipe.elements.push_back({k, k + 1});
  s.pipe.radius_m = 0.5 * d;
  return s;
}

using Contacts = coupling::PipeContacts<contact::LinearSpringDashpot>;

void counters(benchmark::State& state, std::size_t n, std::size_t elements) {
  state.counters["ns/particle"] = benchmark::Counter(static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["elements"] = static_cast<double>(elements);
}

void BM_pipe_contact_rebuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Scene s = scene(n, static_cast<int>(state.range(1)));
  Contacts contacts;
  for (auto _ : state) {
    contacts.rebuild(s.particles, s.pipe, skin_m);
    benchmark::DoNotOptimize(contacts.contacts().data());
  }
  counters(state, n, s.pipe.elements.size());
  state.counters["candidates"] = static_cast<double>(contacts.contacts().size());
}

void BM_soil_pair_search(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Scene s = scene(n, static_cast<int>(state.range(1)));
  search::CellGrid grid;
  std::vector<search::CandidatePair> out;
  for (auto _ : state) {
    grid.find_pairs(s.particles, {}, skin_m, out);
    benchmark::DoNotOptimize(out.data());
  }
  counters(state, n, s.pipe.elements.size());
  state.counters["pairs"] = static_cast<double>(out.size());
}

/// Every particle against every element: the cost the search avoids, and its candidate count.
void BM_pipe_all_pairs(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Scene s = scene(n, static_cast<int>(state.range(1)));
  const auto& p = s.particles;
  std::size_t found = 0;
  for (auto _ : state) {
    found = 0;
    for (const auto& el : s.pipe.elements) {
      const Vec3 a = s.pipe.node_position_m.col(el[0]), b = s.pipe.node_position_m.col(el[1]), ab = b - a;
      for (index_t i = 0; i < p.size(); ++i) {
        const Vec3 x = p.position_m.col(i);
        const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        const double reach = s.pipe.radius_m + skin_m + p.radius_m[i];
        found += (x - a - t * ab).squaredNorm() <= reach * reach;
      }
    }
    benchmark::DoNotOptimize(found);
  }
  Contacts contacts;
  contacts.rebuild(p, s.pipe, skin_m);
  if (found != contacts.contacts().size()) state.SkipWithError("the pipe's search and the all-pairs loop found different candidates");
  counters(state, n, s.pipe.elements.size());
  state.counters["candidates"] = static_cast<double>(found);
}
}  // namespace

BENCHMARK(BM_pipe_contact_rebuild)->ArgsProduct({{10000, 100000, 1000000}, {1, 10}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_soil_pair_search)->ArgsProduct({{10000, 100000, 1000000}, {1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pipe_all_pairs)->ArgsProduct({{10000, 100000, 1000000}, {1, 10}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
