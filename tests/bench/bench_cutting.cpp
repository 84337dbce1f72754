// Particle-steps per second of the solver on the standard cutting case (cutting_bench_scene.hpp,
// ~4500 particles), 1 and 2 threads, with tool particles ("particles") and with the analytic
// tool ("penalty"), pair sums in double and in float (float = 1, SolverOptions::pair_precision;
// float is the library default since session 9), fused renormalisation (the default) in every line.
// Peer (reference §6): ~4.1e5 per core.
//   build/bin/bench_cutting --benchmark_counters_tabular=true
// Every repetition times the same work: a fresh solver (300 untimed warm-up steps) and then
// kSteps timed steps, so the 1- and 2-thread lines cover the same part of the cut. (With a
// minimum time instead, the faster line ran further into the cut, where a step costs more, and
// its speed-up read low: 1.24x float, ~1.0-1.18x penalty.) The repetitions of all lines are
// interleaved in random order (alternated A/B rounds; pass
// --benchmark_enable_random_interleaving=false to turn it off) and the median is the number to
// quote (`_median` rows).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/bench/cutting_bench_scene.hpp"

using namespace sphcut::sph;

namespace {
// The bench_cutting_profile default of the speed tables (README): 1500 steps, ~1.4 s on one thread.
constexpr int kSteps = 1500;

void BM_CuttingStep(benchmark::State& state) {
  const int threads = int(state.range(0));
  const bool penalty = state.range(1) != 0;
  const PairPrecision precision = state.range(2) != 0 ? PairPrecision::kFloat : PairPrecision::kDouble;
  // Set-up before the loop is not timed.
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
    ->Args({2, 0, 0})
    ->Args({1, 0, 1})
    ->Args({2, 0, 1})
    ->Args({1, 1, 0})
    ->Args({2, 1, 0})
    ->Args({1, 1, 1})
    ->Args({2, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(kSteps)
    ->Repetitions(5)
    ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
    ->ComputeStatistics("max", [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); });

int main(int argc, char** argv) {
  // Interleaving on by default; a flag given on the command line comes later and wins.
  std::vector<char*> args(argv, argv + argc);
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  args.insert(args.begin() + 1, interleave);
  int n = int(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
