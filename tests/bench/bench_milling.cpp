// Time of one milling force prediction (one revolution at 1 deg steps, run-in included) for the
// seed's Table 6 tool: analytic (target <= 0.5 ms) and Z-map (target <= 5 ms) on one core.
//   build/bin/bench_milling --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Measured (CPU time medians, 2 loaded cores): Z-map 15.1 -> 8.7..9.5 ms, 15 deg slope 16.4 -> 9.2..10.0 ms
// after the trig/indexing/stamp work; callgrind: 119M -> 75M instructions in zmap_forces per call.
// Window clipping per row and set-up tables (load ~8, medians of three 9-repetition runs, old and
// new binaries alternated): Z-map 9.95 -> 8.65 ms, slope 10.9 -> 9.58 ms, analytic 0.30 ms;
// callgrind per prediction (whole process): 77.1M -> 65.1M, slope 83.3M -> 74.2M. Target not met.
// Sweep plans per (element, phase) reused, row pieces in cell units, sweeps wholly behind the tool
// axis skipped, one sweep call per flute, leaner stock set-up (forces bit-identical): callgrind per
// prediction, zmap_forces 63.2M -> 44.1M (this bench's process, one iteration: 66.0M -> 46.9M),
// slope 72.3M -> 54.2M (75.1M -> 57.0M). Medians of 5 repetitions, old and new binaries alternated 3 times (load 3-5 on
// the 2 cores): Z-map 8.07 / 8.07 / 7.11 -> 4.86 / 4.82 / 4.78 ms, slope 8.97 / 9.31 / 8.10 ->
// 5.77 / 5.67 / 5.66 ms, analytic 0.29 ms both. Target met.
#include <benchmark/benchmark.h>

#include "core/milling/prediction.hpp"

namespace {
using namespace sphcut;

milling::MillingRequest table6(milling::MillingModel model, double slope_deg) {
  milling::MillingRequest r;
  r.cutter = {milling::CutterType::kBall, 8.0, 2, 30.0, 0.0, 0.0};
  r.feed_per_tooth_mm = 0.15;
  r.axial_depth_mm = 2.0;
  r.slope_deg = slope_deg;
  r.model = model;
  r.angle_step_deg = 1.0;
  r.coefficients = coeff::CoefficientModel::from_orthogonal({375, 33.7, 38.7, 0}, {15, 29, 0});
  return r;
}

void run(benchmark::State& state, milling::MillingModel model, double slope_deg) {
  const milling::MillingRequest r = table6(model, slope_deg);
  long elements = 0;
  for (auto _ : state) {
    const milling::MillingPrediction p = milling::predict_milling_forces(r);
    benchmark::DoNotOptimize(p.fx.mean);
    elements = p.edge_elements;
  }
  state.counters["edge_elements"] = static_cast<double>(elements);
}

void BM_AnalyticRevolution(benchmark::State& s) { run(s, milling::MillingModel::kAnalytic, 0.0); }
void BM_ZmapRevolution(benchmark::State& s) { run(s, milling::MillingModel::kZmap, 0.0); }
void BM_ZmapRevolutionSlope15(benchmark::State& s) { run(s, milling::MillingModel::kZmap, 15.0); }
BENCHMARK(BM_AnalyticRevolution)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZmapRevolution)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZmapRevolutionSlope15)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
