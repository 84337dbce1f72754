// Oscillating plate (shared/reference §4), finer than the unit test.
// 1. Default (linear-exact) gradient: the period at 10 and 20 particles across and its
//    first-order Richardson extrapolation T_inf = 2 T_20 - T_10 within 5 % of the thin-plate
//    0.254 s. Measured: N=10 0.2775 s, N=20 0.2677 s (1.054), extrapolated 0.2580 s (1.015)
//    (19 min wall on the shared 2-core box at load ~6-10; the N=8 test below 96 s).
//    Caveat (test_sph_plate.cpp): the surface-gradient error falls faster than 1/N and the
//    artificial-stress bias (~+3.5 %) does not fall at all, so the extrapolation is optimistic.
// 2. Quadratic-exact gradient at 8 across, one full measured period.
// 3. The same with the closing-pairs artificial stress (no smooth part, test_sph_plate.cpp) at 8
//    and 10 across: within 5 % of the thin plate and converging (6 across 1.0606, 8 1.0460,
//    10 1.0406; Gray-Monaghan eps 0.3 at 8: 1.0749).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/unit/sph/plate_case.hpp"

namespace sphcut::sph {
namespace {

testing::PlateRun run(int across, double vf, bool quadratic, double max_periods, double clamp_m,
                      ArtificialStressForm form = ArtificialStressForm::kGrayMonaghan, double as_eps = 0.3) {
  testing::PlateSetup setup;
  setup.particles_across = across;
  setup.vf = vf;
  setup.clamp_m = clamp_m;
  setup.max_periods = max_periods;
  setup.options.second_order_gradient = quadratic;
  setup.options.threads = 0;
  setup.options.artificial_stress_form = form;
  setup.options.artificial_stress_eps = as_eps;
  return testing::run_plate(setup);
}

TEST(SphPlateConvergence, ExtrapolatedPeriodWithinFivePercentOfThinPlate) {
  const double t_ref = testing::thin_plate_period_s();
  const testing::PlateRun n10 = run(10, 0.02, false, 0.7, testing::kClamp);
  const testing::PlateRun n20 = run(20, 0.02, false, 0.7, testing::kClamp);
  const double t_inf = 2.0 * n20.half_period_s - n10.half_period_s;
  std::printf("plate period: N=10 %.4f s, N=20 %.4f s, extrapolated %.4f s, thin plate %.4f s (ratio %.3f)\n",
              n10.half_period_s, n20.half_period_s, t_inf, t_ref, t_inf / t_ref);
  EXPECT_NEAR(t_inf / t_ref, 1.0, 0.05);
  EXPECT_NEAR(n20.half_period_s / t_ref, 1.0, 0.07);
  EXPECT_LT(n20.energy.imbalance, 0.01);
}

TEST(SphPlateConvergence, QuadraticGradientFullPeriodAtEightAcross) {
  const double t_ref = testing::thin_plate_period_s();
  const testing::PlateRun n8 = run(8, 0.01, true, 1.3, 0.01);  // clamp beyond the support 2h
  std::printf("plate N=8 quadratic gradient: full period %.4f s (%.4f T_thin), 2 x half %.4f s; %ld steps, %.0f s\n",
              n8.period_s, n8.period_s / t_ref, n8.half_period_s, n8.steps, n8.wall_s);
  ASSERT_GT(n8.period_s, 0.0);
  EXPECT_NEAR(n8.period_s / t_ref, 1.0, 0.08);  // measured 1.0749 (full and 2 x half); ~3.5 % of it is the artificial stress
  EXPECT_NEAR(n8.half_period_s / n8.period_s, 1.0, 0.01);
  EXPECT_LT(n8.energy.imbalance, 0.01);
}

TEST(SphPlateConvergence, ClosingPairsFullPeriodWithinFivePercentAtEightAndTenAcross) {
  const double t_ref = testing::thin_plate_period_s();
  const auto form = ArtificialStressForm::kClosingPairs;
  const testing::PlateRun n8 = run(8, 0.01, true, 1.3, 0.01, form, 1.0);
  const testing::PlateRun n10 = run(10, 0.01, true, 1.3, 0.01, form, 1.0);
  for (const auto* r : {&n8, &n10})
    std::printf("plate quadratic gradient, closing pairs eps 1: full period %.4f T_thin, 2 x half %.4f; "
                "nn %.3f..%.3f dx; %ld steps, %.0f s\n",
                r->period_s / t_ref, r->half_period_s / t_ref, r->nn_min_over_dx, r->nn_max_over_dx, r->steps,
                r->wall_s);
  ASSERT_GT(n8.period_s, 0.0);
  ASSERT_GT(n10.period_s, 0.0);
  EXPECT_NEAR(n8.period_s / t_ref, 1.0, 0.05);  // measured 1.0460 (second period 1.0452)
  EXPECT_NEAR(n10.period_s / t_ref, 1.0, 0.05);  // measured 1.0406 (1 thread: 102 s at load ~4)
  EXPECT_LT(n10.period_s, n8.period_s);  // converging towards Timoshenko (1.0095) from above
  EXPECT_GT(n10.period_s / t_ref, testing::kTimoshenkoOverThin);
  EXPECT_NEAR(n10.half_period_s / n10.period_s, 1.0, 0.01);
  EXPECT_GT(n10.nn_min_over_dx, 0.97);
  EXPECT_LT(n10.energy.imbalance, 0.01);
}

}  // namespace
}  // namespace sphcut::sph
