// Patch test: the renormalised gradient of a linear field is exact to round-off at every
// particle, free surface and corners included; plain SPH is not at the surface.
#include <gtest/gtest.h>

#include <random>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

struct PatchCase {
  ParticleSet particles;
  std::vector<double> field;
  double dx = 1e-3;
};

// A jittered 12 x 9 block (so the lattice symmetry does not help) and f = 3 x - 2 y + 1.
PatchCase make_patch() {
  PatchCase c;
  testing::add_block(c.particles, 12, 9, c.dx, 0.0, 0.0, 2700.0, ParticleKind::kWorkpiece);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.15 * c.dx, 0.15 * c.dx);
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    c.particles.x_m[i] += jitter(rng);
    c.particles.y_m[i] += jitter(rng);
    c.field.push_back(3.0 * c.particles.x_m[i] - 2.0 * c.particles.y_m[i] + 1.0);
  }
  return c;
}

class PatchTest : public ::testing::TestWithParam<KernelKind> {};

TEST_P(PatchTest, RenormalisedGradientIsExactEverywhere) {
  const PatchCase c = make_patch();
  const auto grad = sph_gradient(c.particles, c.field, 1.3 * c.dx, GetParam(), /*renormalise=*/true);
  for (std::size_t i = 0; i < grad.size(); ++i) {
    EXPECT_NEAR(grad[i].x(), 3.0, 1e-9) << "particle " << i;
    EXPECT_NEAR(grad[i].y(), -2.0, 1e-9) << "particle " << i;
  }
}

TEST_P(PatchTest, PlainGradientIsWrongAtTheFreeSurface) {
  const PatchCase c = make_patch();
  const auto grad = sph_gradient(c.particles, c.field, 1.3 * c.dx, GetParam(), /*renormalise=*/false);
  double worst = 0;
  for (const auto& g : grad) worst = std::max(worst, (g - Eigen::Vector2d(3.0, -2.0)).norm());
  // The kernel support is cut by the surface: about half the neighbours are missing there.
  EXPECT_GT(worst, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Kernels, PatchTest, ::testing::Values(KernelKind::kWendlandC2, KernelKind::kCubicSpline));

}  // namespace
}  // namespace sphcut::sph
