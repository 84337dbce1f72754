// Oscillating cantilever plate (Gray, Monaghan & Swift 2001; shared/reference §4): the period of
// the first bending mode against the thin-plate value T = 2 pi / omega, and the energy ledger
// of this elastic case.
//
// Why coarse plates run long (measured, vf = 0.01, T / T_thin):
// 1. the linear-exact (Randles-Libersky) gradient returns the bending strain of the surface rows
//    at their one-sided neighbourhood's centroid: 11 % low at 6 across, a Rayleigh period of the
//    exact mode of 1.095 (1.036 at 10, 1.003 at 20; test_sph_quadratic_gradient.cpp). Fixed by
//    SolverOptions::second_order_gradient: 6 across 1.185 -> 1.091, 8 across 1.12 -> 1.075.
// 2. the Gray-Monaghan artificial stress (eps 0.3, n 4) scales the tension-side pair forces of
//    the nearest neighbours (f = 1 there) by 1 - eps: +1.4 % per 0.1 of eps at every resolution.
//    Smaller eps does not help: the plate goes unstable (linear gradient: 8 and 10 across at
//    eps 0.1; quadratic gradient: 6 across at 0.1). The closing-pairs form (max(0, f^n - 1),
//    ArtificialStressForm::kClosingPairs) has no such smooth part; at eps 1 it keeps the plate
//    stable and removes the bias: quadratic gradient 6 across 1.0915 -> 1.061, 8 across
//    1.075 -> 1.046 (full periods 1.0460, 1.0452: no drift); at eps 0.3 it does not stabilise.
// 3. what is left: Timoshenko +0.95 % (physics, H/L = 0.1), midpoint quadrature across the
//    thickness and the clamp kink ~+1.5 % at 6 across; amplitude (vf 0.002-0.02), XSPH, time step
//    and clamp length (beyond 2h) < 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/sph/solver.hpp"
#include "tests/unit/sph/plate_case.hpp"

namespace sphcut::sph {
namespace {

using testing::PlateRun;
using testing::PlateSetup;
using testing::run_plate;
using testing::thin_plate_period_s;

TEST(OscillatingPlate, PeriodWithinFivePercentOfThinPlateAtEightAcross) {
  const double t_ref = thin_plate_period_s();
  ASSERT_NEAR(t_ref, 0.2541, 0.0005);
  PlateSetup setup;
  setup.particles_across = 8;
  setup.clamp_m = 0.01;     // 4 dx, beyond the support 2h = 2.6 dx: the period does not change
  setup.max_periods = 0.6;  // half a period: 2 x half 1.0467, the full one 1.0460, the next 1.0452
  setup.options.second_order_gradient = true;
  setup.options.artificial_stress_form = ArtificialStressForm::kClosingPairs;
  setup.options.artificial_stress_eps = 1.0;  // 0.3 does not keep the plate stable
  const PlateRun run = run_plate(setup);
  const EnergyLedger& e = run.energy;
  const double ratio = run.half_period_s / t_ref;
  const double mech_drift = std::abs(e.kinetic_j_per_m + e.elastic_j_per_m - e.initial_kinetic_j_per_m -
                                     e.initial_elastic_j_per_m) / e.initial_kinetic_j_per_m;
  std::printf("plate N=8 quadratic gradient, closing-pairs artificial stress: period (2 x half) %.4f s, "
              "thin plate %.4f s, ratio %.4f; nn %.3f..%.3f dx; %ld steps %.1f s; ledger imbalance %.2e, "
              "mechanical drift %.2e, W_art/KE0 %.2e\n",
              run.half_period_s, t_ref, ratio, run.nn_min_over_dx, run.nn_max_over_dx, run.steps, run.wall_s,
              e.imbalance, mech_drift, e.artificial_j_per_m / e.initial_kinetic_j_per_m);
  EXPECT_NEAR(ratio, 1.0, 0.05);
  // all known biases lengthen it, Timoshenko alone by 0.95 %
  EXPECT_GT(ratio, testing::kTimoshenkoOverThin);
  // No clumping. Measured at this half period: nn 0.988..1.000 dx here; unstable runs, eps 0.6:
  // 0.974 (W_art/KE0 0.064), eps 0.3: 0.953 (0.36), no artificial stress: 0.937 (ratio 2.0).
  EXPECT_GT(run.nn_min_over_dx, 0.98);
  EXPECT_LT(run.nn_max_over_dx, 1.02);
  // Elastic case: the ledger balances to < 1 % and the mechanical energy stays within 1.5 %
  // (measured 1.15 %: the artificial viscosity's share, W_art/KE0 1.16 %).
  EXPECT_LT(e.imbalance, 0.01);
  EXPECT_LT(mech_drift, 0.015);
}

}  // namespace
}  // namespace sphcut::sph
