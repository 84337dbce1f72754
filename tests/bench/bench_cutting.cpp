// Particle-steps per second of the solver on the standard cutting case (cutting_bench_scene.hpp,
// ~4500 particles), 1 and 2 threads, with tool particles ("particles") and with the analytic
// tool ("penalty"), pair sums in double and in float (float = 1, SolverOptions::pair_precision).
// Peer (reference §6): ~4.1e5 per core.
//   build-cut/bin/bench_cutting --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "tests/bench/cutting_bench_scene.hpp"

using namespace sphcut::sph;

namespace {
void BM_CuttingStep(benchmark::State& state) {
  const int threads = int(state.range(0));
  const bool penalty = state.range(1) != 0;
  const PairPrecision precision = state.range(2) != 0 ? PairPrecision::kFloat : PairPrecision::kDouble;
  Solver solver = sphcut::bench::make_cutting_bench_solver(threads, penalty, precision);
  const double n = double(solver.particles().size());
  for (auto _ : state) benchmark::DoNotOptimize(solver.step());
  state.counters["particles"] = n;
  state.counters["particle_steps_per_s"] = benchmark::Counter(n * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["per_thread"] =
      benchmark::Counter(n * double(state.iterations()) / threads, benchmark::Counter::kIsRate);
  state.counters["peer_per_core"] = 4.1e5;
}
}  // namespace

BENCHMARK(BM_CuttingStep)
    ->ArgNames({"threads", "penalty", "float"})
    ->Args({1, 0, 0})
    ->Args({1, 0, 1})
    ->Args({2, 0, 0})
    ->Args({2, 0, 1})
    ->Args({1, 1, 0})
    ->Args({1, 1, 1})
    ->Args({2, 1, 0})
    ->Args({2, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK_MAIN();
