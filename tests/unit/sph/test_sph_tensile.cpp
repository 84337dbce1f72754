// Tensile instability (shared/reference §4): a 21 x 21 elastic square pulled apart by its end
// columns. Without a remedy, SPH particles under tension clump and the block tears; the
// Gray-Monaghan artificial stress keeps the spacing uniform. Metric: the spread of the
// nearest-neighbour distance over the interior particles, relative to its mean.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/sph/artificial_stress.hpp"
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

SpacingStats pull(double artificial_stress_eps, KernelKind kernel, int steps,
                  ArtificialStressForm form = ArtificialStressForm::kGrayMonaghan) {
  const int n = 21;
  const double dx = 1.0 / (n - 1);
  ParticleSet p;
  testing::add_block(p, 1, n, dx, 0.0, 0.0, 1.0, ParticleKind::kFixed);
  testing::add_block(p, n - 2, n, dx, dx, 0.0, 1.0, ParticleKind::kWorkpiece);
  testing::add_block(p, 1, n, dx, 1.0, 0.0, 1.0, ParticleKind::kTool);
  SolverOptions opt;
  opt.kernel = kernel;
  opt.artificial_stress_eps = artificial_stress_eps;
  opt.artificial_stress_form = form;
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

// The closing-pairs form at the eps the plate needs: measured nn min/mean 0.93, max/mean 1.05
// (0.82 / 1.14 at eps 0.6); at 3000 steps (24 % strain) 0.60 / 1.11.
TEST(TensileInstability, ClosingPairsArtificialStressKeepsSpacingUniform) {
  const SpacingStats s = pull(1.0, KernelKind::kWendlandC2, kSteps, ArtificialStressForm::kClosingPairs);
  EXPECT_GT(s.min_over_mean, 0.65);
  EXPECT_LT(s.max_over_mean, 1.25);
}

// The smooth part of the artificial stress: a lattice stretched 4 % along x (mass scaled, so the
// density and the EOS pressure stay at rest) under sigma_xx = s0 (1 + x/L). The x-acceleration
// of the interior particles, from the first step's SPH sums, against the same without the term.
// Gray-Monaghan (f^n) softens the pair forces of the nearest neighbours and so changes it; the
// closing-pairs form must not: no pair is closer than dx (the y pairs at dx carry no force from
// an R with sigma_xx only). shift_dx moves the centre particle towards its +x neighbour: a
// closing pair, which the closing-pairs form must push apart.
constexpr int kSide = 15, kCentre = 7 * kSide + 7;
std::vector<double> smooth_tension_ax(double eps, ArtificialStressForm form, double shift_dx = 0.0) {
  const int n = kSide;
  const double dx = 1e-3, stretch = 1.04, rho = 1.0, s0 = 1e4, len = n * dx;
  ParticleSet p;
  testing::add_block(p, n, n, dx, 0.0, 0.0, rho, ParticleKind::kWorkpiece);
  p.sxx_pa.assign(p.size(), 0.0);
  p.szz_pa.assign(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x_m[i] *= stretch;
    p.mass_kg_per_m[i] *= stretch;
    p.sxx_pa[i] = s0 * (1.0 + p.x_m[i] / len);
    p.szz_pa[i] = -p.sxx_pa[i];  // deviatoric
  }
  p.x_m[kCentre] += shift_dx * dx;
  SolverOptions opt;
  opt.artificial_stress_eps = eps;
  opt.artificial_stress_form = form;
  opt.av_alpha = opt.av_beta = 0.0;
  opt.threads = 1;
  Solver solver(std::move(p), testing::elastic_material(1e7, 0.4, rho), opt, dx);
  std::vector<double> ax(n * n, 0.0);
  solver.set_external_force([&](const ParticleSet& s, std::vector<double>& a, std::vector<double>&, double) {
    for (std::size_t i = 0; i < s.size(); ++i) ax[s.id[i]] = a[i];
    return Eigen::Vector2d(0, 0);
  });
  solver.step();
  return ax;
}

TEST(ArtificialStress, ClosingPairsFormExertsNoForceOnASmoothlyStrainedLattice) {
  const auto plain = smooth_tension_ax(0.0, ArtificialStressForm::kGrayMonaghan);
  const auto gray = smooth_tension_ax(0.3, ArtificialStressForm::kGrayMonaghan);
  const auto closing = smooth_tension_ax(1.0, ArtificialStressForm::kClosingPairs);
  const int n = kSide;
  double ref = 0, d_gray = 0, d_closing = 0;
  for (int j = 3; j < n - 3; ++j)  // interior: beyond the support (2h = 2.6 dx) of every edge
    for (int i = 3; i < n - 3; ++i) {
      const int k = j * n + i;
      ref = std::max(ref, std::abs(plain[k]));
      d_gray = std::max(d_gray, std::abs(gray[k] - plain[k]));
      d_closing = std::max(d_closing, std::abs(closing[k] - plain[k]));
    }
  std::printf("smooth tension: interior |ax| %.3e, change by Gray-Monaghan %.3e, by closing pairs %.3e\n",
              ref, d_gray, d_closing);
  ASSERT_GT(ref, 0.0);
  EXPECT_GT(d_gray, 0.05 * ref);   // the bias the closing-pairs form removes
  EXPECT_LT(d_closing, 1e-9 * ref);  // none
  // A pair closed to 0.84 dx: pushed apart (the centre particle back towards -x).
  const double push = smooth_tension_ax(1.0, ArtificialStressForm::kClosingPairs, 0.2)[kCentre] -
                      smooth_tension_ax(0.0, ArtificialStressForm::kGrayMonaghan, 0.2)[kCentre];
  std::printf("closing pair: extra ax of the centre particle %.3e\n", push);
  EXPECT_LT(push, -0.05 * ref);
}

TEST(ArtificialStress, PairFactorsArePowersForEveryAllowedExponent) {
  for (int n = 1; n <= 8; ++n)
    for (double f : {0.0, 0.3, 0.9, 1.0, 1.7, 2.8}) {
      const double p = std::pow(f, n);
      EXPECT_NEAR(artificial_stress_factor(f, n), p, 1e-14 * std::max(1.0, p)) << "n " << n << " f " << f;
      EXPECT_NEAR(artificial_stress_closing_factor(f, n), std::max(0.0, p - 1.0), 1e-14 * std::max(1.0, p));
    }
}

}  // namespace
}  // namespace sphcut::sph
