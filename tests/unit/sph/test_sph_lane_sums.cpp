// lane_sums16 reduces up to 16 float vectors at once; the pair pass relies on it giving exactly the
// bits of lane_sum per vector (same pairwise tree), so a run's results do not depend on which of
// the two reduced a particle's sums.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/sph/simd_level.hpp"

using namespace sphcut::sph;

TEST(LaneSums, MergedReductionGivesTheBitsOfOneVectorAtATime) {
  std::mt19937 rng(7);
  // Wide dynamic range and both signs, so a different addition order would show in the bits.
  std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int trial = 0; trial < 200; ++trial) {
    alignas(64) float v[16][16];
    for (auto& row : v)
      for (float& x : row) x = std::ldexp(mantissa(rng), exponent(rng));
    const int count = 1 + trial % 16;
    const float* ptr[16];
    for (int k = 0; k < 16; ++k) ptr[k] = v[k];
    double merged[16];
    lane_sums16(ptr, count, merged);
    for (int k = 0; k < count; ++k) {
      const double one = lane_sum(v[k]);
      ASSERT_EQ(merged[k], one) << "vector " << k << " of " << count << ", trial " << trial;
    }
  }
}

TEST(LaneSums, MergedReductionIsTheSumWithinFloatRoundOff) {
  alignas(64) float v[3][16];
  double exact[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 16; ++l) {
      v[k][l] = float(0.1 * (k + 1) * (l + 1));
      exact[k] += double(v[k][l]);
    }
  const float* ptr[3] = {v[0], v[1], v[2]};
  double merged[3];
  lane_sums16(ptr, 3, merged);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(merged[k], exact[k], 1e-6 * exact[k]);
}
