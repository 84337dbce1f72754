// Oscillating cantilever plate (Gray, Monaghan & Swift 2001; shared/reference §4): the period of
// the first bending mode against the thin-plate value T = 2 pi / omega, and the energy ledger
// of this elastic case.
//
// Why coarse plates run long (measured, vf = 0.01, T / T_thin; tables in the s2-plate report):
// 1. the linear-exact (Randles-Libersky) gradient returns the bending strain of the surface rows
//    at their one-sided neighbourhood's centroid: 11 % low at 6 across, a Rayleigh period of the
//    exact mode of 1.095 (1.036 at 10, 1.003 at 20; test_sph_quadratic_gradient.cpp). Fixed by
//    SolverOptions::second_order_gradient: 6 across 1.185 -> 1.091, 8 across 1.12 -> 1.075.
// 2. the artificial stress (eps 0.3, n 4) scales the tension-side pair forces of the nearest
//    neighbours (f = 1 there) by 1 - eps: about +3.5 % at EVERY resolution (without it: 6 across
//    -3.9 %, 10 across -3.1 % on a half-length plate), which is why N=20 still reads 1.054.
//    Without it the plate is unstable from 8 across (6 across with the quadratic gradient).
// 3. smaller: Timoshenko +0.95 % (physics, H/L = 0.1), midpoint quadrature across the
//    thickness and the clamp kink ~+1.5 % at 6 across; amplitude (vf 0.002-0.02), XSPH, time step
//    and clamp length (beyond 2h) < 1 %.
// So 5 % at a CI-affordable resolution needs a tensile-instability remedy without that bias;
// this test asserts what the quadratic gradient reaches at 6 across.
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

TEST(OscillatingPlate, QuadraticGradientPeriodWithinTenPercentAtSixAcross) {
  const double t_ref = thin_plate_period_s();
  ASSERT_NEAR(t_ref, 0.2541, 0.0005);
  PlateSetup setup;
  setup.particles_across = 6;
  setup.clamp_m = 0.01;     // 3 dx, beyond the support 2h = 2.6 dx: the period does not change
  setup.max_periods = 0.6;  // half a period: the full one measured 1.0915 against 1.0914 here
  setup.options.second_order_gradient = true;
  const PlateRun run = run_plate(setup);
  const EnergyLedger& e = run.energy;
  const double mech_drift = std::abs(e.kinetic_j_per_m + e.elastic_j_per_m - e.initial_kinetic_j_per_m -
                                     e.initial_elastic_j_per_m) / e.initial_kinetic_j_per_m;
  std::printf("plate N=6 quadratic gradient: period (2 x half) %.4f s, thin plate %.4f s, ratio %.4f; %ld steps "
              "%.1f s; ledger imbalance %.2e, mechanical drift %.2e, W_art/KE0 %.2e\n",
              run.half_period_s, t_ref, run.half_period_s / t_ref, run.steps, run.wall_s, e.imbalance, mech_drift,
              e.artificial_j_per_m / e.initial_kinetic_j_per_m);
  // measured 1.091: 1.0095 Timoshenko x ~1.035 artificial stress x ~1.015 quadrature and clamp
  EXPECT_NEAR(run.half_period_s / t_ref, 1.0, 0.10);
  EXPECT_GT(run.half_period_s / t_ref, 1.0);  // all known biases lengthen it
  // Elastic case: the ledger balances to < 1 % and the mechanical energy stays within 1.5 %.
  EXPECT_LT(e.imbalance, 0.01);
  EXPECT_LT(mech_drift, 0.015);
}

}  // namespace
}  // namespace sphcut::sph
