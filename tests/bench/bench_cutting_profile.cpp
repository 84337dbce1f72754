// A fixed-work companion of bench_cutting for profilers and accuracy checks (no Google Benchmark
// loop, so a callgrind run measures exactly `steps` solver steps):
//   bench_cutting_profile steps [threads] [penalty] [float] [fused]   the bench_cutting scene (Ti6Al4V,
//       feed 100 um, 10 particles per feed, 300 warm-up steps), then `steps` timed steps; prints
//       particles, particle-steps per CPU-second and the mean tool force of the timed steps. float = 1:
//       float pair sums (SolverOptions::pair_precision).
//   bench_cutting_profile ortho [particles_per_feed] [float] [cfl] [fused]  the coarse AA7075-T6 cut of
//       the unit tests (feed 200 um, 1 mm): Fc, Ft, chip thickness, for comparing numerical variants.
//   bench_cutting_profile stability [cases] [float] [fused]  `sphcut study stability --defaults-only`
//       with the given pair precision (the study CLI has no solver options): summary table.
//   bench_cutting_profile scaling [rounds] [steps] [float] [fused] [skin]  the bench scene on 1 and 2 threads
//       side by side (two solvers, identical states), `steps` timed steps on each in turn per round: per-round
//       speed-up, the 2-thread run's CPU time against the 1-thread run's, and their medians. On a shared
//       virtual machine a 2-thread run is slowed whenever one of its vCPUs is, so the speed-up varies from
//       round to round far more than each rate: paired short rounds show that spread instead of one number.
// fused: SolverOptions::fused_renormalisation, 0 or 1; left out: the default.
// Profile the timed steps only:
//   valgrind --tool=callgrind --dump-instr=no --toggle-collect='*timed_steps*' bench_cutting_profile 20
#include <time.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/sph/cutting/chip_geometry.hpp"
#include "core/sph/cutting/orthogonal_run.hpp"
#include "core/sph/solver.hpp"
#include "core/study/characterisation.hpp"
#include "core/study/stability_matrix.hpp"
#include "core/study/stability_run.hpp"
#include "tests/bench/core_round_trip.hpp"
#include "tests/bench/cutting_bench_scene.hpp"

using namespace sphcut::sph;

namespace {
double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Not inlined so that callgrind's --toggle-collect can name it.
[[gnu::noinline]] void timed_steps(Solver& solver, int steps, double& fx_sum, double& fy_sum) {
  for (int i = 0; i < steps; ++i) {
    solver.step();
    fx_sum += solver.tool_force_n_per_m().x();
    fy_sum += solver.tool_force_n_per_m().y();
  }
}

int run_steps(int steps, int threads, bool penalty, PairPrecision precision, const SolverOptions& opts) {
  Solver solver = sphcut::bench::make_cutting_bench_solver(threads, penalty, precision, opts);
  double fx = 0, fy = 0;
  const double c0 = cpu_s();
  const auto w0 = std::chrono::steady_clock::now();
  timed_steps(solver, steps, fx, fy);
  const double cpu = cpu_s() - c0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double n = double(solver.particles().size());
  std::printf("%s fused %d skin %g sorts %ld particles %.0f steps %d threads %d cpu_s %.3f wall_s %.3f particle_steps_per_cpu_s %.4g "
              "particle_steps_per_wall_s %.4g fx_n_per_mm %.6f fy_n_per_mm %.6f\n",
              precision == PairPrecision::kFloat ? "float" : "double", int(opts.fused_renormalisation),
              opts.neighbour_skin, solver.cell_sorts(), n, steps, threads, cpu, wall, n * steps / cpu, n * steps / wall, 1e-3 * fx / steps, 1e-3 * fy / steps);
  return 0;
}

int run_scaling(int rounds, int steps, PairPrecision precision, const SolverOptions& opts) {
  Solver one = sphcut::bench::make_cutting_bench_solver(1, false, precision, opts);
  Solver two = sphcut::bench::make_cutting_bench_solver(2, false, precision, opts);
  const double n = double(one.particles().size());
  std::vector<double> rate1, rate2, speedup, cpu_ratio, trip_ns;
  auto timed = [&](Solver& s, double& cpu, double& wall) {
    double fx = 0, fy = 0;
    const double c0 = cpu_s();
    const auto w0 = std::chrono::steady_clock::now();
    timed_steps(s, steps, fx, fy);
    cpu = cpu_s() - c0;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  };
  std::printf("%s fused %d skin %g particles %.0f steps per round %d\n", precision == PairPrecision::kFloat ? "float" : "double",
              int(opts.fused_renormalisation), opts.neighbour_skin, n, steps);
  std::printf("round  1-thread particle-steps/s  2-thread particle-steps/s  speed-up  2-thread CPU / 1-thread CPU"
              "  CPU 0-1 round trip ns\n");
  for (int r = 0; r < rounds; ++r) {
    double cpu1, wall1, cpu2, wall2;
    trip_ns.push_back(sphcut::bench::cross_cpu_round_trip_ns());  // the host's placement of the vCPUs now
    timed(one, cpu1, wall1);
    timed(two, cpu2, wall2);
    rate1.push_back(n * steps / wall1);
    rate2.push_back(n * steps / wall2);
    speedup.push_back(wall1 / wall2);
    cpu_ratio.push_back(cpu2 / cpu1);
    std::printf("%5d  %26.4g  %25.4g  %8.3f  %27.3f  %22.0f\n", r + 1, rate1.back(), rate2.back(), speedup.back(),
                cpu_ratio.back(), trip_ns.back());
  }
  std::printf("median %26.4g  %25.4g  %8.3f  %27.3f  %22.0f\n", median(rate1), median(rate2), median(speedup),
              median(cpu_ratio), median(trip_ns));
  std::printf("speed-up min %.3f max %.3f; same state on both: %s\n", *std::min_element(speedup.begin(), speedup.end()),
              *std::max_element(speedup.begin(), speedup.end()),
              one.tool_force_n_per_m() == two.tool_force_n_per_m() ? "yes" : "NO");
  return 0;
}

int run_ortho(double ppf, PairPrecision precision, double cfl, const SolverOptions& opts) {
  OrthogonalSpec s = sphcut::study::seed_characterisation_spec();  // AA7075-T6, rake 0, r 20 um, 10 m/s
  s.feed_um = 200;
  s.particles_per_feed = ppf;
  s.cut_length_mm = 1.0;
  s.threads = 1;
  s.solver = opts;
  s.solver.pair_precision = precision;
  s.solver.cfl = cfl;
  const auto r = run_orthogonal(s);
  std::printf("%s fused %d skin %g cfl %.3f ppf %.0f particles %ld steps %ld fc_n_per_mm %.4f +- %.4f ft_n_per_mm %.4f +- %.4f "
              "chip_thickness_um %.3f chip_type %s energy_imbalance %.5f wall_s %.2f\n",
              precision == PairPrecision::kFloat ? "float" : "double", int(opts.fused_renormalisation),
              opts.neighbour_skin, cfl, ppf, r.particles, r.steps, r.fc_n_per_mm, r.fc_stderr_n_per_mm, r.ft_n_per_mm, r.ft_stderr_n_per_mm,
              r.chip_thickness_um, r.chip_type.c_str(), r.energy_imbalance, r.wall_s);
  return 0;
}
int run_stability(int cases, PairPrecision precision, const SolverOptions& opts) {
  auto specs = sphcut::study::default_settings_cases(cases);
  for (auto& s : specs) {
    s.solver.pair_precision = precision;
    s.solver.fused_renormalisation = opts.fused_renormalisation;
    s.solver.neighbour_skin = opts.neighbour_skin;
  }
  const auto outcomes = sphcut::study::run_stability_matrix(specs);
  for (const auto& c : outcomes)
    std::printf("%s %s v=%.3g feed=%.0f: %s, %ld steps, %.2f dx, imb %.4f\n", c.spec.material_name.c_str(),
                c.spec.contact.c_str(), c.spec.speed_m_per_s, c.spec.feed_um, sphcut::study::to_string(c.verdict).c_str(),
                c.steps, c.travel_dx, c.energy_imbalance);
  std::printf("pair precision %s fused %d skin %g\n%s", precision == PairPrecision::kFloat ? "float" : "double",
              int(opts.fused_renormalisation), opts.neighbour_skin,
              sphcut::study::stability_summary_text(outcomes).c_str());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  auto precision_arg = [&](int k) {  // not given: the library default (float since session 9)
    if (argc <= k) return SolverOptions{}.pair_precision;
    return std::atoi(argv[k]) != 0 ? PairPrecision::kFloat : PairPrecision::kDouble;
  };
  auto options_arg = [&](int k) {
    SolverOptions o;
    if (argc > k) o.fused_renormalisation = std::atoi(argv[k]) != 0;  // default: on (session 9)
    if (argc > k + 1) o.neighbour_skin = std::atof(argv[k + 1]);  // SolverOptions::neighbour_skin (default 0.02)
    return o;
  };
  if (argc >= 2 && std::strcmp(argv[1], "ortho") == 0)
    return run_ortho(argc >= 3 ? std::atof(argv[2]) : 4.0, precision_arg(3), argc >= 5 ? std::atof(argv[4]) : 0.3,
                     options_arg(5));
  if (argc >= 2 && std::strcmp(argv[1], "scaling") == 0) {
    const int rounds = argc >= 3 ? std::atoi(argv[2]) : 9, steps = argc >= 4 ? std::atoi(argv[3]) : 300;
    if (rounds <= 0 || steps <= 0) {
      std::fprintf(stderr, "scaling: rounds and steps must be positive\n");
      return 2;
    }
    return run_scaling(rounds, steps, precision_arg(4), options_arg(5));
  }
  if (argc >= 2 && std::strcmp(argv[1], "stability") == 0)
    return run_stability(argc >= 3 ? std::atoi(argv[2]) : 12, precision_arg(3), options_arg(4));
  const int steps = argc >= 2 ? std::atoi(argv[1]) : 200;
  const int threads = argc >= 3 ? std::atoi(argv[2]) : 1;
  const bool penalty = argc >= 4 && std::atoi(argv[3]) != 0;
  if (steps <= 0 || threads <= 0) {
    std::fprintf(stderr, "usage: bench_cutting_profile steps [threads] [penalty 0|1] [float 0|1] [fused 0|1] [skin] | "
                         "ortho [ppf] [float 0|1] [cfl] [fused 0|1] [skin] | scaling [rounds] [steps] [float 0|1] [fused 0|1] [skin] | stability [cases] [float 0|1] [fused 0|1] "
                         "[skin]\n");
    return 2;
  }
  return run_steps(steps, threads, penalty, precision_arg(4), options_arg(5));
}
