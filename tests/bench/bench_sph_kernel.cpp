// Particle-steps per second of the SPH solver with all physics on (renormalisation, corrected
// momentum, artificial viscosity and stress, XSPH, JC plasticity, heating, conduction) on a
// ~20k-particle block of Ti6Al4V sheared by a moving rigid tool row, at 1 and 2 threads.
// Peer figure (shared/reference §6): ETH IWF CPU code, ~4.1e5 particle-steps/s on one core.
// particle_steps_per_s is per wall second (all threads); particle_steps_per_cpu_s per core-second.
//   build-sph/bin/bench_sph_kernel --benchmark_min_time=2
// On a shared (oversubscribed) machine set OMP_WAIT_POLICY=passive, or spinning threads waste the
// CPU the other thread is waiting for.
#include <benchmark/benchmark.h>

#include <time.h>

#include <cstdint>

#include "core/sph/solver.hpp"

namespace {

using namespace sphcut::sph;

Solver make_block(int threads) {
  const double dx = 5e-6;
  const int nx = 200, ny = 100;  // 20,000 particles: bottom rows fixed, top rows tool
  const Material mat = find_material("Ti6Al4V-Johnson");
  ParticleSet p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      p.x_m.push_back(i * dx);
      p.y_m.push_back(j * dx);
      p.vx_m_per_s.push_back(0);
      p.vy_m_per_s.push_back(0);
      p.mass_kg_per_m.push_back(mat.density_kg_m3 * dx * dx);
      p.rho_kg_per_m3.push_back(mat.density_kg_m3);
      const auto kind = j < 3 ? ParticleKind::kFixed : (j >= ny - 3 ? ParticleKind::kTool : ParticleKind::kWorkpiece);
      p.kind.push_back(static_cast<std::uint8_t>(kind));
      p.id.push_back(static_cast<std::int32_t>(p.id.size()));
    }
  SolverOptions opt;
  opt.threads = threads;
  opt.heat_conduction = true;
  Solver s(std::move(p), mat, opt, dx);
  s.set_tool_velocity(20.0, 0.0);  // shears the block plastically within a few hundred steps
  for (int k = 0; k < 50; ++k) s.step();
  return s;
}

void BM_SolverStep(benchmark::State& state) {
  Solver solver = make_block(static_cast<int>(state.range(0)));
  const double n = static_cast<double>(solver.particles().size());
  // CPU time of all threads: on a shared machine this gives the per-core rate even when the
  // wall clock is stretched by other processes.
  auto cpu_s = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  };
  const double cpu0 = cpu_s();
  for (auto _ : state) solver.step();
  const double cpu = cpu_s() - cpu0;
  state.counters["particle_steps_per_cpu_s"] = n * static_cast<double>(state.iterations()) / cpu;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peer_particle_steps_per_s"] = 4.1e5;
  state.counters["particles"] = n;
}
BENCHMARK(BM_SolverStep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
