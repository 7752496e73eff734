// Contact search: build-and-query time per particle for the cell grid, Verlet cells and the
// kd-tree, N = 1e3 to 1e6, monodisperse and polydisperse (1:3, 1:10); brute force up to 3e4.
// The cost-versus-N exponent: bench/search_exponent.sh fits it from this program's JSON output.
#include <benchmark/benchmark.h>

#include <pipedem/pipedem.hpp>

#include <random>

namespace {
using namespace pipedem;

// N spheres at solid fraction about 0.3 in a cube, radii uniform in [r_max / ratio, r_max].
dem::ParticleSet cloud(std::size_t n, double ratio) {
  std::mt19937 rng(5);
  const double r_max = 1e-3, r_min = r_max / ratio;
  std::uniform_real_distribution<double> rad(r_min, r_max);
  std::vector<double> r(n);
  double volume = 0;
  for (auto& x : r) {
    x = rad(rng);
    volume += 4.0 / 3.0 * pi * x * x * x;
  }
  const double side = std::cbrt(volume / 0.3);
  std::uniform_real_distribution<double> pos(0, side);
  dem::ParticleSet p;
  p.reserve(n);
  p.position_m.resize(3, static_cast<Eigen::Index>(n));
  p.radius_m.resize(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    p.position_m.col(static_cast<Eigen::Index>(i)) = Vec3(pos(rng), pos(rng), pos(rng));
    p.radius_m[static_cast<Eigen::Index>(i)] = r[i];
  }
  return p;
}

template <class S>
void BM_search(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double ratio = static_cast<double>(state.range(1));
  const auto p = cloud(n, ratio);
  S search;
  std::vector<search::CandidatePair> out;
  for (auto _ : state) {
    search.find_pairs(p, {}, 0.1e-3, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["ns/particle"] = benchmark::Counter(static_cast<double>(n) * 1e-9,
                                                     benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pairs/particle"] = static_cast<double>(out.size()) / static_cast<double>(n);
}

void sizes(benchmark::internal::Benchmark* b, std::int64_t max_n) {
  for (std::int64_t ratio : {1, 3, 10})
    for (std::int64_t n = 1000; n <= max_n; n *= 10) {
      b->Args({n, ratio});
      if (n * 3 <= max_n) b->Args({n * 3, ratio});
    }
  b->Unit(benchmark::kMillisecond);
}
}  // namespace

BENCHMARK(BM_search<search::CellGrid>)->Apply([](auto* b) { sizes(b, 1000000); });
BENCHMARK(BM_search<search::VerletCells>)->Apply([](auto* b) { sizes(b, 1000000); });
BENCHMARK(BM_search<search::KdTree>)->Apply([](auto* b) { sizes(b, 1000000); });
BENCHMARK(BM_search<search::BruteForce>)->Apply([](auto* b) { sizes(b, 30000); });
BENCHMARK_MAIN();
