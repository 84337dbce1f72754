// Particle-steps per second of the solver on a standard cutting case, 1 and 2 threads:
// Ti6Al4V (Johnson 1985 law, like the ETH IWF peer of reference §6), feed 100 um, 10 particles
// per feed, rake 0, clearance 7, edge radius 10 um, 10 m/s, 1 mm cut (~6000 particles), with tool
// particles ("particles") and with the analytic tool ("penalty"). The tool is first driven
// 300 steps into the workpiece so the timed steps include contact. Peer: ~4.1e5 per core.
//   build-cut/bin/bench_cutting --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <memory>

#include "core/sph/cutting/penalty_contact.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/solver.hpp"

using namespace sphcut::sph;

namespace {
void BM_CuttingStep(benchmark::State& state) {
  const int threads = int(state.range(0));
  const bool penalty = state.range(1) != 0;
  const Material mat = find_material("Ti6Al4V-Johnson");
  const ToolProfile tool({0, 7, 10e-6, 0, 0}, 4e-3);
  SceneOptions so;
  so.feed_m = 100e-6;
  so.particles_per_feed = 10;
  so.cut_length_m = 1e-3;
  const SceneLayout scene = plan_scene(so, tool);
  SolverOptions opts;
  opts.threads = threads;
  Solver solver(build_scene_particles(scene, tool, mat.density_kg_m3, mat.jc.tr_k, !penalty), mat, opts,
                scene.dx_m);
  const double v = 10;
  solver.set_tool_velocity(-v, 0);
  if (penalty) {
    auto contact = std::make_shared<PenaltyContact>(tool, scene, v, mat.youngs_pa, PenaltyOptions{});
    solver.set_external_force([contact](const ParticleSet& p, std::vector<double>& ax, std::vector<double>& ay,
                                        double t) { return (*contact)(p, ax, ay, t); });
  }
  for (int i = 0; i < 300; ++i) solver.step();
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
    ->ArgNames({"threads", "penalty"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK_MAIN();
