// SolverOptions::fused_renormalisation: B computed inside the force pass, the neighbours' momentum
// stress terms with the previous evaluation's B. What it must keep: the velocity gradient exact for
// linear fields (free surface included), linear momentum conserved to round-off, the same bits on
// one and two threads, and the forces of the separate pass to well within the lag's O(1e-3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"
#include "tests/bench/cutting_bench_scene.hpp"

namespace sphcut::sph {
namespace {

class FusedRenormalisation : public ::testing::TestWithParam<bool> {};

// A jittered free 14 x 10 block moving with v = G x and no accelerations (the hook removes them,
// XSPH off), so v stays linear in the current positions. An exact velocity gradient gives every
// particle, surface and corners included, the same density and deviatoric stress after each step.
TEST_P(FusedRenormalisation, VelocityGradientOfALinearFieldIsExactEverywhere) {
  const double dx = 1e-5, rho0 = 2700;
  const Material mat = testing::elastic_material(70e9, 0.33, rho0);
  ParticleSet p;
  testing::add_block(p, 14, 10, dx, 0.0, 0.0, rho0, ParticleKind::kWorkpiece);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
  const double gxx = 4e4, gxy = 2.5e4, gyx = -1.5e4, gyy = -3e4;  // 1/s: dilation, shear and spin
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x_m[i] += jitter(rng);
    p.y_m[i] += jitter(rng);
    p.vx_m_per_s[i] = gxx * p.x_m[i] + gxy * p.y_m[i];
    p.vy_m_per_s[i] = gyx * p.x_m[i] + gyy * p.y_m[i];
  }
  SolverOptions opt;
  opt.threads = 1;
  opt.xsph_eps = 0;
  opt.pair_precision = PairPrecision::kDouble;  // exactness to double round-off (float: test_sph_float_pairs)
  opt.fused_renormalisation = GetParam();
  Solver solver(std::move(p), mat, opt, dx);
  solver.set_external_force([](const ParticleSet&, std::vector<double>& ax, std::vector<double>& ay, double) {
    std::fill(ax.begin(), ax.end(), 0.0);
    std::fill(ay.begin(), ay.end(), 0.0);
    return Eigen::Vector2d(0, 0);
  });
  // step 1 computes B before the pass either way; steps 2.. are the fused ones
  for (int k = 0; k < 6; ++k) {
    solver.step();
    const ParticleSet& s = solver.particles();
    auto spread = [&](const std::vector<double>& f) {
      const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
      return *hi - *lo;
    };
    const double drho = std::abs(s.rho_kg_per_m3[0] - rho0);
    const double s_scale = std::max({std::abs(s.sxx_pa[0]), std::abs(s.syy_pa[0]), std::abs(s.sxy_pa[0])});
    ASSERT_GT(drho, 1e-6 * rho0) << "step " << k + 1 << ": the block does deform";
    // density to its storage round-off (1e-16 of rho, ~1e-11 of the change)
    EXPECT_LT(spread(s.rho_kg_per_m3), 1e-8 * drho) << "step " << k + 1;
    for (const auto* f : {&s.sxx_pa, &s.syy_pa, &s.sxy_pa, &s.szz_pa})
      EXPECT_LT(spread(*f), 1e-9 * s_scale) << "step " << k + 1;
    if (k == 5)
      std::printf("fused %d: density spread %.1e of its change, stress spread %.1e of the stress\n", int(GetParam()),
                  spread(s.rho_kg_per_m3) / drho, spread(s.sxy_pa) / s_scale);
  }
}

// A free elastic block with random velocities: the pair force stays antisymmetric with the lagged
// B of the neighbours, so the total momentum holds to round-off while stresses build up.
TEST_P(FusedRenormalisation, FreeBlockConservesLinearMomentum) {
  const double dx = 1e-5, rho0 = 2700;
  const Material mat = testing::elastic_material(70e9, 0.33, rho0);
  ParticleSet p;
  testing::add_block(p, 16, 12, dx, 0.0, 0.0, rho0, ParticleKind::kWorkpiece);
  testing::set_random_velocities(p, 11, 2.0);
  SolverOptions opt;
  opt.threads = 1;
  opt.pair_precision = PairPrecision::kDouble;  // conservation to double round-off
  opt.fused_renormalisation = GetParam();
  Solver solver(std::move(p), mat, opt, dx);
  auto momentum = [&](double& abs_sum) {
    const ParticleSet& s = solver.particles();
    Eigen::Vector2d m(0, 0);
    abs_sum = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      m += s.mass_kg_per_m[i] * Eigen::Vector2d(s.vx_m_per_s[i], s.vy_m_per_s[i]);
      abs_sum += s.mass_kg_per_m[i] * std::hypot(s.vx_m_per_s[i], s.vy_m_per_s[i]);
    }
    return m;
  };
  double scale = 0;
  const Eigen::Vector2d p0 = momentum(scale);
  for (int k = 0; k < 80; ++k) solver.step();
  double scale_now = 0;
  const Eigen::Vector2d drift = momentum(scale_now) - p0;
  double smax = 0;
  for (double s : solver.particles().sxy_pa) smax = std::max(smax, std::abs(s));
  std::printf("fused %d: momentum drift %.1e of sum m|v|, max |sxy| %.2e Pa\n", int(GetParam()), drift.norm() / scale,
              smax);
  EXPECT_GT(smax, 1e6) << "stresses built up (the stress terms were exercised)";
  EXPECT_LT(drift.norm(), 1e-12 * scale);
}

INSTANTIATE_TEST_SUITE_P(SeparateAndFused, FusedRenormalisation, ::testing::Values(false, true));

// The lag changes the forces by far less than the chip's own run-to-run spread: in the bench
// scene (tool particles in contact) the tool force of 200 steps agrees with the separate pass.
TEST(FusedRenormalisationCut, ToolForceMatchesTheSeparatePass) {
  for (const PairPrecision precision : {PairPrecision::kDouble, PairPrecision::kFloat}) {
    SolverOptions fused;
    fused.fused_renormalisation = true;
    SolverOptions separate;
    separate.fused_renormalisation = false;
    Solver a = sphcut::bench::make_cutting_bench_solver(1, false, precision, separate);
    Solver b = sphcut::bench::make_cutting_bench_solver(1, false, precision, fused);
    Eigen::Vector2d fa(0, 0), fb(0, 0);
    for (int k = 0; k < 200; ++k) {
      a.step();
      b.step();
      fa += a.tool_force_n_per_m();
      fb += b.tool_force_n_per_m();
    }
    const double rel = (fa - fb).norm() / fa.norm();
    std::printf("%s: tool force of 200 steps, fused vs separate: %.1e relative\n",
                precision == PairPrecision::kFloat ? "float" : "double", rel);
    EXPECT_GT(std::abs(fa.x()), 1e3 * 200) << "the tool is cutting";
    EXPECT_LT(rel, 1e-3);
    EXPECT_GT(rel, 0.0) << "the switch changed nothing: is the fused path taken?";
  }
}

}  // namespace
}  // namespace sphcut::sph
