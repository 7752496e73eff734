// Newmark steps per second for a pipe of 100 and 1,000 elements (elastic, small displacement):
// paper 000's steel pipe, fixed ends, a load at mid-span. The effective stiffness is factorised
// once in setup; each step is two sparse products and one solve.
#include <benchmark/benchmark.h>

#include <pipedem/beam.hpp>

namespace {
using namespace pipedem;
using namespace pipedem::beam;

void BM_beam_newmark_elastic(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto m = Model::straight(Vec3::Zero(), Vec3(0.12 * n, 0, 0), n, AnnularSection::from_diameters(0.1778, 0.1690),
                           LinearElastic{2.0e11, 0.3, 7850});
  m.fix(0);
  m.fix(static_cast<index_t>(n));
  const SparseMatrix k = m.stiffness(), mass = m.mass();
  Newmark nm;
  nm.setup(k, mass, rayleigh_damping(mass, k, 1.631, 0.1083e-3), m.prescribed, 1e-4);
  const auto dofs = static_cast<Eigen::Index>(m.dofs());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs);
  f[Model::dof(static_cast<index_t>(n / 2), 2)] = -1e4;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs);
  Newmark::State s{zero, zero, zero};
  for (auto _ : state) {
    nm.step(s, f, zero);
    benchmark::DoNotOptimize(s.u.data());
  }
  state.counters["steps/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["dofs"] = static_cast<double>(dofs);
}
}  // namespace

BENCHMARK(BM_beam_newmark_elastic)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
