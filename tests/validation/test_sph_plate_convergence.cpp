// Oscillating plate, converged: the period at 10 and 20 particles across the thickness and its
// Richardson extrapolation (first order: T_inf = 2 T_20 - T_10, the error falls like 1/N) must be
// within 5 % of the thin-plate value 0.254 s (shared/reference §4), with the default
// (linear-exact) gradient. Measured before the harness change: N=10 0.2775 s, N=20 0.2677 s
// (1.054), extrapolated 0.2580 s (1.015); about 1 min of CPU.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/unit/sph/plate_case.hpp"

namespace sphcut::sph {
namespace {

testing::PlateRun run(int across) {
  testing::PlateSetup setup;
  setup.particles_across = across;
  setup.vf = 0.02;
  setup.max_periods = 0.7;  // half a period is enough here
  setup.options.threads = 0;
  return testing::run_plate(setup);
}

TEST(SphPlateConvergence, ExtrapolatedPeriodWithinFivePercentOfThinPlate) {
  const double t_ref = testing::thin_plate_period_s();
  const testing::PlateRun n10 = run(10);
  const testing::PlateRun n20 = run(20);
  const double t_inf = 2.0 * n20.half_period_s - n10.half_period_s;
  std::printf("plate period: N=10 %.4f s, N=20 %.4f s, extrapolated %.4f s, thin plate %.4f s (ratio %.3f)\n",
              n10.half_period_s, n20.half_period_s, t_inf, t_ref, t_inf / t_ref);
  EXPECT_NEAR(t_inf / t_ref, 1.0, 0.05);
  EXPECT_NEAR(n20.half_period_s / t_ref, 1.0, 0.07);
  EXPECT_LT(n20.energy.imbalance, 0.01);
}

}  // namespace
}  // namespace sphcut::sph
