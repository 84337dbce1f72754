// Shear traction of the rigid tool wall (tool_boundary.hpp). The momentum sum across the wall,
// m_b (sigma_a/rho_a^2 + sigma_b/rho_b^2) grad W, carries a material stress at full strength only
// when the tool particle b carries that stress too. With the pressure alone (the default) a
// uniformly sheared block next to the wall is not in equilibrium, and a plastic layer dragged by the
// tool slips at the wall at ~0.55 of its shear flow stress k; with tool_shear_from_material the wall
// sticks (AA7075 seed fit: beta_a 32.9 vs 39.4 deg, core/sph/cutting/README.md). Both are asserted,
// so either wall changing its character fails a test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/sph/material.hpp"
#include "core/sph/solver.hpp"
#include "tests/unit/sph/sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

// Largest speed after three steps of a block in uniform pure shear (s_xy = tau, p = 0) inside a
// closed tool box three layers thick; `scale` is the speed a wall particle gains from an
// unbalanced tau over the same time. In equilibrium the block stays at rest.
double max_speed_of_sheared_block_in_box(double tau_pa, bool with_shear, double& scale) {
  const Material mat = testing::elastic_material(70e9, 0.33, 2700);
  const double dx = 1e-5, rho = mat.density_kg_m3;
  ParticleSet p;
  testing::add_block(p, 16, 16, dx, 0.0, 0.0, rho, ParticleKind::kWorkpiece);
  const std::size_t n_block = p.size();
  testing::add_block(p, 22, 3, dx, -3 * dx, -3 * dx, rho, ParticleKind::kTool);
  testing::add_block(p, 22, 3, dx, -3 * dx, 16 * dx, rho, ParticleKind::kTool);
  testing::add_block(p, 3, 16, dx, -3 * dx, 0.0, rho, ParticleKind::kTool);
  testing::add_block(p, 3, 16, dx, 16 * dx, 0.0, rho, ParticleKind::kTool);
  p.sxy_pa.assign(p.size(), 0.0);
  for (std::size_t i = 0; i < n_block; ++i) p.sxy_pa[i] = tau_pa;
  SolverOptions opt;
  opt.threads = 1;
  opt.tool_shear_from_material = with_shear;
  Solver s(std::move(p), mat, opt, dx);
  for (int k = 0; k < 3; ++k) s.step();
  scale = tau_pa / (rho * dx) * s.time_s();
  double vmax = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    if (s.particles().kind[i] == static_cast<std::uint8_t>(ParticleKind::kWorkpiece))
      vmax = std::max(vmax, std::hypot(s.particles().vx_m_per_s[i], s.particles().vy_m_per_s[i]));
  return vmax;
}

TEST(ToolWallShear, StickingToolBoxHoldsUniformlyShearedBlockInEquilibrium) {
  double scale = 0;
  const double v = max_speed_of_sheared_block_in_box(100e6, true, scale);
  std::printf("max speed %.3g m/s (scale %.3g m/s)\n", v, scale);
  // measured: 1.0 % of the scale with the material's shear on the tool particles (the 1 %-compressed
  // block of test_tool_particle_density: 0.9 %)
  EXPECT_LT(v, 0.02 * scale);
}

TEST(ToolWallShear, PressureOnlyToolBoxLetsAShearedBlockSlip) {
  double scale = 0;
  const double v = max_speed_of_sheared_block_in_box(100e6, false, scale);
  std::printf("max speed %.3g m/s (scale %.3g m/s)\n", v, scale);
  EXPECT_GT(v, 0.2 * scale);  // measured 35 %: the wall holds only the material's half of the shear
}

// Mean tangential force per unit contact length (Pa) that rigid rows sliding at 20 m/s exert on a
// perfectly plastic layer (JC B = C = 0, no softening: flow stress A) resting on fixed rows, over
// the last half of a nominal shear of 1. Tool and base rows overhang the layer by 4 spacings at
// each end so the contact length stays the layer's length.
// wall_mu >= 0: the tool rows' Coulomb bound (tool_wall_friction.hpp, normals facing the layer);
// imbalance (if given): the energy ledger's at the end.
double sheared_layer_traction_pa(bool with_shear, double& k_pa, double wall_mu = -1, double* imbalance = nullptr) {
  Material mat = find_material("AA7075-T6");
  mat.jc.b_pa = 0;
  mat.jc.c = 0;
  k_pa = mat.jc.a_pa / std::sqrt(3.0);  // von Mises, simple shear
  const double dx = 2e-5;
  const int nx = 40, ny = 6, over = 4;
  ParticleSet p;
  testing::add_block(p, nx + 2 * over, 3, dx, -over * dx, 0.0, mat.density_kg_m3, ParticleKind::kFixed);
  testing::add_block(p, nx, ny, dx, 0.0, 3 * dx, mat.density_kg_m3, ParticleKind::kWorkpiece);
  testing::add_block(p, nx + 2 * over, 3, dx, -over * dx, (3 + ny) * dx, mat.density_kg_m3, ParticleKind::kTool);
  SolverOptions opt;
  opt.threads = 1;
  opt.thermal_softening = false;
  opt.tool_shear_from_material = with_shear;
  std::vector<Eigen::Vector2d> normals;
  if (wall_mu >= 0)
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) {
        if (normals.size() <= std::size_t(p.id[i])) normals.resize(std::size_t(p.id[i]) + 1, Eigen::Vector2d::Zero());
        normals[std::size_t(p.id[i])] = Eigen::Vector2d(0, -1);
      }
  Solver s(std::move(p), mat, opt, dx);
  if (wall_mu >= 0) s.set_tool_wall_friction(normals, wall_mu);
  const double v = 20.0, gap = (ny + 1) * dx, travel = 1.0 * gap;
  s.set_tool_velocity(v, 0.0);
  double sum = 0;
  long count = 0;
  while (v * s.time_s() < travel) {
    s.step();
    if (v * s.time_s() > 0.5 * travel) {
      sum += -s.tool_force_n_per_m().x();  // the layer resists the tool's motion
      ++count;
    }
  }
  if (imbalance) *imbalance = s.energy().imbalance;
  return sum / count / (nx * dx);
}

TEST(ToolWallShear, StickingToolDragsAPerfectlyPlasticLayerAtItsShearFlowStress) {
  double k = 0;
  const double traction = sheared_layer_traction_pa(true, k);
  std::printf("traction %.1f MPa, k = A/sqrt(3) = %.1f MPa, ratio %.3f\n", traction / 1e6, k / 1e6, traction / k);
  // Measured 0.895 (0.842 / 0.921 for 20 / 80 columns: the free ends of the layer, deficit
  // ~0.05 + 2.1 / columns); with the tool's shear at zero 0.550 (0.530 / 0.545): the wall slips at ~k/2.
  EXPECT_GT(traction / k, 0.85);
  EXPECT_LT(traction / k, 1.02);
}

TEST(ToolWallShear, PressureOnlyToolSlipsOverAPlasticLayerAtAboutHalfItsShearFlowStress) {
  double k = 0;
  const double traction = sheared_layer_traction_pa(false, k);
  std::printf("traction %.1f MPa, k = %.1f MPa, ratio %.3f\n", traction / 1e6, k / 1e6, traction / k);
  EXPECT_GT(traction / k, 0.4);  // measured 0.550: a slipping wall, like a friction factor m ~ 0.55
  EXPECT_LT(traction / k, 0.7);
}

// The Coulomb bound on the same layer, which the rows only graze (no normal load): frictionless
// and mu 0.5 both let the layer slip, so the tool drags it with what the bound leaves alone (the
// artificial viscosity and stress of the pairs) only. The slip's power is booked: the ledger
// closes as tightly as the sticking wall's.
TEST(ToolWallShear, WallFrictionLetsAnUnpressedLayerSlipAndKeepsTheLedgerClosed) {
  double k = 0, imbalance_stick = 0;
  const double stick = sheared_layer_traction_pa(true, k, -1, &imbalance_stick);
  for (const double mu : {0.0, 0.5}) {
    double imbalance = 0;
    const double traction = sheared_layer_traction_pa(true, k, mu, &imbalance);
    std::printf("mu %.1f: traction %.1f MPa (sticking %.1f), k %.1f MPa, ratio %.3f; imbalance %.4f (sticking %.4f)\n",
                mu, traction / 1e6, stick / 1e6, k / 1e6, traction / k, imbalance, imbalance_stick);
    EXPECT_LT(traction / k, 0.25);  // measured 0.076 (mu 0) and 0.144 (mu 0.5), sticking 0.895
    EXPECT_LT(imbalance, 0.01);  // measured 0.0000 / 0.0003, sticking 0.0003
  }
}

// The solver refuses a bound it cannot apply, by the field's name.
TEST(ToolWallShear, WallFrictionRefusesWhatItCannotBound) {
  const Material mat = testing::elastic_material(70e9, 0.33, 2700);
  auto solver_with = [&](SolverOptions opt) {
    ParticleSet p;
    testing::add_block(p, 4, 4, 1e-5, 0.0, 0.0, 2700, ParticleKind::kWorkpiece);
    testing::add_block(p, 4, 2, 1e-5, 0.0, -2e-5, 2700, ParticleKind::kTool);
    opt.threads = 1;
    return Solver(std::move(p), mat, opt, 1e-5);
  };
  auto refused = [](Solver& s, std::vector<Eigen::Vector2d> normals, double mu) {
    try {
      s.set_tool_wall_friction(std::move(normals), mu);
      ADD_FAILURE() << "accepted mu " << mu;
    } catch (const InvalidArgument& e) {
      EXPECT_EQ(e.field(), "wall_friction");
    }
  };
  Solver s = solver_with({});
  const std::vector<Eigen::Vector2d> up(24, Eigen::Vector2d(0, 1));
  refused(s, up, -0.1);
  refused(s, up, std::nan(""));
  refused(s, {Eigen::Vector2d(0, 2)}, 0.5);  // not a unit normal
  EXPECT_NO_THROW(s.set_tool_wall_friction(up, 0.5));
  SolverOptions no_tool_stress;
  no_tool_stress.tool_stress_from_material = false;
  Solver t = solver_with(no_tool_stress);
  refused(t, up, 0.5);
  SolverOptions quadratic;
  quadratic.second_order_gradient = true;
  Solver q = solver_with(quadratic);
  refused(q, up, 0.5);
}

}  // namespace
}  // namespace sphcut::sph
