// Rigid tool particles (tool_boundary.hpp): they keep their density (a rigid body has no
// volumetric strain) and carry the pressure of the material next to them, so a tool wall holds a
// uniformly compressed block in equilibrium. The old treatment (EOS pressure of a density
// integrated by continuity) is kept as an option and shown to drift and to under-support.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/sph/solver.hpp"
#include "tests/unit/sph/sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

// Max |density change| of the tool particles after a tool block slid 5 spacings along the top
// of an elastic block, one spacing above it (within the kernel support, not pressed in).
double tool_density_drift_after_sliding(bool from_material) {
  const Material mat = testing::elastic_material(70e9, 0.33, 2700);
  const double dx = 1e-5, v = 20.0;
  ParticleSet p;
  testing::add_block(p, 30, 6, dx, 0.0, 0.0, mat.density_kg_m3, ParticleKind::kWorkpiece);
  testing::add_block(p, 30, 3, dx, 0.0, -3 * dx, mat.density_kg_m3, ParticleKind::kFixed);
  testing::add_block(p, 12, 3, dx, 20 * dx, 6 * dx, mat.density_kg_m3, ParticleKind::kTool);
  SolverOptions opt;
  opt.threads = 1;
  opt.tool_stress_from_material = from_material;
  Solver s(std::move(p), mat, opt, dx);
  s.set_tool_velocity(-v, 0.0);
  while (s.time_s() < 5 * dx / v) s.step();
  double drift = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    if (s.particles().kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool))
      drift = std::max(drift, std::abs(s.particles().rho_kg_per_m3[i] / mat.density_kg_m3 - 1));
  return drift;
}

TEST(ToolParticleDensity, SlidingToolKeepsItsDensity) {
  EXPECT_EQ(tool_density_drift_after_sliding(true), 0.0);
  // by continuity it drifts (measured: -15 %, i.e. -10 GPa, after 8 spacings)
  EXPECT_GT(tool_density_drift_after_sliding(false), 0.01);
}

// Largest speed after one step of a block compressed uniformly by 1 % (EOS pressure p0) inside a
// closed tool box three layers thick: in equilibrium it stays at rest.
double max_speed_in_box(bool from_material, double& scale) {
  const Material mat = testing::elastic_material(70e9, 0.33, 2700);
  const double dx = 1e-5, rho = 1.01 * mat.density_kg_m3;
  ParticleSet p;
  testing::add_block(p, 16, 16, dx, 0.0, 0.0, rho, ParticleKind::kWorkpiece);
  testing::add_block(p, 22, 3, dx, -3 * dx, -3 * dx, mat.density_kg_m3, ParticleKind::kTool);
  testing::add_block(p, 22, 3, dx, -3 * dx, 16 * dx, mat.density_kg_m3, ParticleKind::kTool);
  testing::add_block(p, 3, 16, dx, -3 * dx, 0.0, mat.density_kg_m3, ParticleKind::kTool);
  testing::add_block(p, 3, 16, dx, 16 * dx, 0.0, mat.density_kg_m3, ParticleKind::kTool);
  SolverOptions opt;
  opt.threads = 1;
  opt.tool_stress_from_material = from_material;
  Solver s(std::move(p), mat, opt, dx);
  for (int k = 0; k < 3; ++k) s.step();
  const double k = mat.youngs_pa / (3 * (1 - 2 * mat.poisson));
  scale = 0.01 * k / (rho * dx) * s.time_s();  // the speed a wall particle gains from an unbalanced p0
  double vmax = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    vmax = std::max(vmax, std::hypot(s.particles().vx_m_per_s[i], s.particles().vy_m_per_s[i]));
  return vmax;
}

TEST(ToolParticleDensity, ToolBoxHoldsUniformlyCompressedBlockInEquilibrium) {
  double scale = 0;
  const double v_material = max_speed_in_box(true, scale);
  std::printf("max speed %.3g m/s (scale %.3g m/s) with the material's stress\n", v_material, scale);
  // Not zero: the tool keeps rho0 while the block is 1 % denser, so the pair sums across the
  // wall are not exactly symmetric (measured 0.9 % of the scale; 34 % by continuity).
  EXPECT_LT(v_material, 0.02 * scale);
  // a tool without the material's stress pulls the compressed block into its walls
  const double v_continuity = max_speed_in_box(false, scale);
  std::printf("max speed %.3g m/s with the continuity density\n", v_continuity);
  EXPECT_GT(v_continuity, 0.1 * scale);
}

}  // namespace
}  // namespace sphcut::sph
