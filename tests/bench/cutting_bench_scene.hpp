#pragma once
// The standard cutting benchmark scene, shared by bench_cutting and bench_cutting_profile:
// Ti6Al4V (Johnson 1985 law, like the ETH IWF peer of reference §6), feed 100 um, 10 particles
// per feed, rake 0, clearance 7, edge radius 10 um, 10 m/s, 1 mm cut, with tool particles or the
// analytic (penalty) tool, driven 300 steps into the workpiece so that timed steps include contact.
#include <memory>

#include "core/sph/cutting/penalty_contact.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/solver.hpp"

namespace sphcut::bench {

/// opts: the solver options apart from threads and pair precision (defaults unless given).
inline sph::Solver make_cutting_bench_solver(int threads, bool penalty,
                                             sph::PairPrecision precision = sph::SolverOptions{}.pair_precision,
                                             sph::SolverOptions opts = {}) {
  using namespace sph;
  const Material mat = find_material("Ti6Al4V-Johnson");
  const ToolProfile tool({0, 7, 10e-6, 0, 0}, 4e-3);
  SceneOptions so;
  so.feed_m = 100e-6;
  so.particles_per_feed = 10;
  so.cut_length_m = 1e-3;
  const SceneLayout scene = plan_scene(so, tool);
  opts.threads = threads;
  opts.pair_precision = precision;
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
  return solver;
}

}  // namespace sphcut::bench
