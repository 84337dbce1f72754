// Rigid tool particles and the external-force hook: the force reported on the tool is exactly
// what the material loses in momentum (Newton's third law of the pair sums), with the right sign.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

Eigen::Vector2d workpiece_momentum(const ParticleSet& p) {
  Eigen::Vector2d m(0, 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == static_cast<std::uint8_t>(ParticleKind::kWorkpiece))
      m += p.mass_kg_per_m[i] * Eigen::Vector2d(p.vx_m_per_s[i], p.vy_m_per_s[i]);
  return m;
}

// A free aluminium block (no fixed particles) struck from the left by a tool block at 20 m/s.
Solver make_impact(EosKind eos = EosKind::kLinear, PairPrecision precision = PairPrecision::kDouble) {
  Material mat = find_material("Al6061-T6");
  mat.eos = eos;
  const double dx = 1e-5;
  ParticleSet p;
  testing::add_block(p, 20, 10, dx, 0.0, 0.0, mat.density_kg_m3, ParticleKind::kWorkpiece);
  testing::add_block(p, 4, 6, dx, -4.0 * dx - 0.2 * dx, 2.0 * dx, mat.density_kg_m3, ParticleKind::kTool);
  SolverOptions opt;
  opt.threads = 1;
  opt.pair_precision = precision;
  Solver s(std::move(p), mat, opt, dx);
  s.set_tool_velocity(20.0, 0.0);
  return s;
}

class ToolParticles : public ::testing::TestWithParam<std::tuple<EosKind, PairPrecision>> {};

TEST_P(ToolParticles, ForceOnToolBalancesMaterialMomentum) {
  const auto [eos, precision] = GetParam();
  Solver solver = make_impact(eos, precision);
  for (int k = 0; k < 60; ++k) solver.step();
  // one more step: the leapfrog kick uses dt_avg = (dt_prev + dt) / 2
  const double dt_prev = solver.last_dt_s();
  const Eigen::Vector2d p0 = workpiece_momentum(solver.particles());
  const double dt = solver.step();
  const Eigen::Vector2d dp = workpiece_momentum(solver.particles()) - p0;
  const Eigen::Vector2d f = solver.tool_force_n_per_m();
  EXPECT_LT(f.x(), 0.0);  // the material pushes back against the advancing tool
  // Double: to round-off. Float pair sums: each particle's acceleration carries float round-off
  // of its gross pair sum (u = 6e-8 of stresses larger than the net force), so the balance holds
  // to float round-off (measured 6e-8), not 1e-9.
  const double tol = precision == PairPrecision::kFloat ? 1e-6 : 1e-9;
  std::printf("momentum balance: |dp + F dt| / |dp| = %.2e, %.2e\n",
              std::abs(dp.x() + f.x() * 0.5 * (dt_prev + dt)) / std::abs(dp.x()),
              std::abs(dp.y() + f.y() * 0.5 * (dt_prev + dt)) / std::abs(dp.x()));
  EXPECT_NEAR(dp.x(), -f.x() * 0.5 * (dt_prev + dt), tol * std::abs(dp.x()));
  EXPECT_NEAR(dp.y(), -f.y() * 0.5 * (dt_prev + dt), tol * std::abs(dp.x()));
  // the tool particles moved rigidly by exactly v dt
  const ParticleSet& s = solver.particles();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) {
      EXPECT_DOUBLE_EQ(s.vx_m_per_s[i], 20.0);
      EXPECT_DOUBLE_EQ(s.sxx_pa[i], 0.0);
    }
}

INSTANTIATE_TEST_SUITE_P(Eos, ToolParticles,
                         ::testing::Combine(::testing::Values(EosKind::kLinear, EosKind::kMieGruneisen),
                                            ::testing::Values(PairPrecision::kDouble, PairPrecision::kFloat)));

TEST(ExternalForce, HookAccelerationsAndToolForceAreApplied) {
  Solver solver = make_impact();
  solver.set_tool_velocity(0.0, 0.0);  // tool at rest and not yet touching: only the hook acts
  const double g = 1e5;                 // m/s^2 on every workpiece particle
  int calls = 0;
  solver.set_external_force([&](const ParticleSet& p, std::vector<double>& ax, std::vector<double>& ay, double) {
    ++calls;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) ay[i] -= g;
    return Eigen::Vector2d(1.5, -2.5);
  });
  const Eigen::Vector2d p0 = workpiece_momentum(solver.particles());
  const double dt = solver.step();
  EXPECT_EQ(calls, 1);
  double mass = 0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i)
    if (solver.particles().kind[i] == 0) mass += solver.particles().mass_kg_per_m[i];
  const Eigen::Vector2d dp = workpiece_momentum(solver.particles()) - p0;
  EXPECT_NEAR(dp.y(), -mass * g * 0.5 * dt, 1e-6 * mass * g * dt);  // first leapfrog half kick
  const Eigen::Vector2d f = solver.tool_force_n_per_m();
  EXPECT_NEAR(f.x(), 1.5, 1e-3);
  EXPECT_NEAR(f.y(), -2.5, 1e-3);
}

}  // namespace
}  // namespace sphcut::sph
