// Tensile instability (shared/reference §4): a 21 x 21 elastic square pulled apart by its end
// columns. Without a remedy, SPH particles under tension clump and the block tears; the
// Gray-Monaghan artificial stress keeps the spacing uniform. Metric: the spread of the
// nearest-neighbour distance over the interior particles, relative to its mean.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

struct SpacingStats {
  double min_over_mean = 0, max_over_mean = 0;  ///< nearest-neighbour distance extremes / mean
};

SpacingStats spacing(const ParticleSet& p) {
  std::vector<double> nn;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    double best = INFINITY;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i) best = std::min(best, std::hypot(p.x_m[i] - p.x_m[j], p.y_m[i] - p.y_m[j]));
    nn.push_back(best);
  }
  double mean = 0;
  for (double d : nn) mean += d / nn.size();
  return {*std::min_element(nn.begin(), nn.end()) / mean, *std::max_element(nn.begin(), nn.end()) / mean};
}

SpacingStats pull(double artificial_stress_eps, KernelKind kernel, int steps) {
  const int n = 21;
  const double dx = 1.0 / (n - 1);
  ParticleSet p;
  testing::add_block(p, 1, n, dx, 0.0, 0.0, 1.0, ParticleKind::kFixed);
  testing::add_block(p, n - 2, n, dx, dx, 0.0, 1.0, ParticleKind::kWorkpiece);
  testing::add_block(p, 1, n, dx, 1.0, 0.0, 1.0, ParticleKind::kTool);
  SolverOptions opt;
  opt.kernel = kernel;
  opt.artificial_stress_eps = artificial_stress_eps;
  opt.threads = 1;
  // The steps and limits below were measured with the pulling column's stress from its own
  // continuity density (it pulls with its own tension as well as the block's). With the
  // material's stress in the column the plain block tears later (measured with the full-stress
  // variant of tool_boundary.hpp: nn max/mean 1.41, min/mean 0.67 at 3000 steps; 1.94 / 0.46 at 4800).
  opt.tool_stress_from_material = false;
  Solver solver(std::move(p), testing::elastic_material(1e7, 0.4, 1.0), opt, dx);
  solver.set_tool_velocity(20.0, 0.0);  // the right column pulls at 20 m/s relative to the left one
  SpacingStats s;
  for (int k = 1; k <= steps; ++k) {
    solver.step();
    if (getenv("VERBOSE") && k % 200 == 0) {
      s = spacing(solver.particles());
      std::printf("eps %.2f step %d t %.3e: nn min/mean %.3f max/mean %.3f\n", artificial_stress_eps, k,
                  solver.time_s(), s.min_over_mean, s.max_over_mean);
    }
  }
  return spacing(solver.particles());
}

// 1500 steps = 6 ms at 20 m/s: about 12 % nominal strain. Measured (Wendland C2, h = 1.3 dx):
// without the remedy min nn / mean ~ 0.25 (pairs collapse, the block tears), with it ~ 0.79.
constexpr int kSteps = 1500;

TEST(TensileInstability, PlainSphClumpsUnderTension) {
  const SpacingStats s = pull(0.0, KernelKind::kWendlandC2, kSteps);
  EXPECT_LT(s.min_over_mean, 0.4);
  EXPECT_GT(s.max_over_mean, 1.3);
}

TEST(TensileInstability, ArtificialStressKeepsSpacingUniform) {
  const SpacingStats s = pull(0.3, KernelKind::kWendlandC2, kSteps);
  EXPECT_GT(s.min_over_mean, 0.65);
  EXPECT_LT(s.max_over_mean, 1.25);
}

}  // namespace
}  // namespace sphcut::sph
