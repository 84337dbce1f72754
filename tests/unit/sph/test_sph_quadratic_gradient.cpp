// Quadratic patch test: the second-order corrected gradient (quadratic_gradient.hpp) of a
// quadratic field is exact to round-off at every particle, free surface included, where the
// Randles-Libersky one is not; and what that does to the bending stiffness of the reference
// plate (strain energy of the exact first mode, as a Rayleigh period, no time stepping).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/sph/quadratic_gradient.hpp"
#include "core/sph/solver.hpp"
#include "tests/unit/sph/plate_case.hpp"

namespace sphcut::sph {
namespace {

// A jittered 12 x 9 block (lattice symmetry does not help) and f = 2 x^2 - 3 x y + y^2 + x - y, x, y in mm.
struct QuadraticPatch {
  ParticleSet particles;
  std::vector<double> field;
  std::vector<Eigen::Vector2d> exact;
  double dx = 1e-3;
};

QuadraticPatch make_patch() {
  QuadraticPatch c;
  testing::add_block(c.particles, 12, 9, c.dx, 0.0, 0.0, 2700.0, ParticleKind::kWorkpiece);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.15 * c.dx, 0.15 * c.dx);
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    const double x = (c.particles.x_m[i] += jitter(rng)) / c.dx, y = (c.particles.y_m[i] += jitter(rng)) / c.dx;
    c.field.push_back(2 * x * x - 3 * x * y + y * y + x - y);
    c.exact.emplace_back((4 * x - 3 * y + 1) / c.dx, (-3 * x + 2 * y - 1) / c.dx);
  }
  return c;
}

class QuadraticPatchTest : public ::testing::TestWithParam<KernelKind> {};

TEST_P(QuadraticPatchTest, QuadraticGradientIsExactAtEveryParticle) {
  const QuadraticPatch c = make_patch();
  std::size_t fallbacks = 99;
  const auto grad = quadratic_gradient(c.particles, c.field, 1.3 * c.dx, GetParam(), &fallbacks);
  EXPECT_EQ(fallbacks, 0u);  // corners included: a quarter-disc neighbourhood still fits a quadratic
  for (std::size_t i = 0; i < grad.size(); ++i)
    EXPECT_LT((grad[i] - c.exact[i]).norm(), 1e-8 * c.exact[i].norm() + 1e-6) << "particle " << i;
}

TEST_P(QuadraticPatchTest, RenormalisedGradientIsNotExactForQuadraticsAtTheSurface) {
  const QuadraticPatch c = make_patch();
  const auto grad = sph_gradient(c.particles, c.field, 1.3 * c.dx, GetParam(), /*renormalise=*/true);
  double worst = 0;
  for (std::size_t i = 0; i < grad.size(); ++i) worst = std::max(worst, (grad[i] - c.exact[i]).norm() * c.dx);
  // one-sided neighbourhood: the linear fit returns the gradient near the neighbourhood's
  // centroid, about 0.5 dx inside: an error ~ |Hessian| dx / 2 (Hessian entries 2..4 per mm^2)
  EXPECT_GT(worst, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Kernels, QuadraticPatchTest,
                         ::testing::Values(KernelKind::kWendlandC2, KernelKind::kCubicSpline));

// The cause of the long coarse plate periods: at 6 particles across, the linear-exact strain
// of the exact first bending mode holds ~16 % too little energy (surface rows 11 % low in
// strain), a Rayleigh period ~9 % long before any time stepping; the quadratic-exact strain
// leaves ~3 % (midpoint quadrature across the thickness, 1 - 1/N^2, and the kink at the clamp).
TEST(PlateBendingStiffness, QuadraticStrainRemovesTheSurfaceDeficit) {
  const double linear6 = testing::rayleigh_period_ratio(6, 1.3, KernelKind::kWendlandC2, false);
  const double quadratic6 = testing::rayleigh_period_ratio(6, 1.3, KernelKind::kWendlandC2, true);
  const double linear10 = testing::rayleigh_period_ratio(10, 1.3, KernelKind::kWendlandC2, false);
  const double quadratic10 = testing::rayleigh_period_ratio(10, 1.3, KernelKind::kWendlandC2, true);
  std::printf("Rayleigh period / thin plate: N=6 linear %.4f quadratic %.4f; N=10 linear %.4f quadratic %.4f\n",
              linear6, quadratic6, linear10, quadratic10);
  EXPECT_GT(linear6, 1.06);
  EXPECT_NEAR(quadratic6, 1.0, 0.035);
  EXPECT_NEAR(quadratic10, 1.0, 0.02);
  EXPECT_LT(quadratic10 - 1.0, 0.5 * (linear10 - 1.0));
}

}  // namespace
}  // namespace sphcut::sph
