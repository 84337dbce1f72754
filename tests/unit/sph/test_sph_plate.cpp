// Oscillating cantilever plate (Gray, Monaghan & Swift 2001; shared/reference §4): the period of
// the first bending mode against the thin-plate value T = 2 pi / omega, and the energy ledger
// of this elastic case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/sph/solver.hpp"
#include "tests/unit/sph/plate_case.hpp"

namespace sphcut::sph {
namespace {

using testing::run_plate;
using testing::thin_plate_period_s;
using testing::PlateRun;

// Six particles across: the cheapest resolution that is stable. SPH plates run long at coarse
// resolution (measured period / thin-plate: 1.35 at N=4, 1.18 at N=6, 1.12 at 8, 1.09 at 10, 1.07 at
// 14, 1.054 at 20: about 0.016 + 0.76/N); the 5 % check on the converged value is
// tests/validation/test_sph_plate_convergence.cpp (extrapolated 1.015).
TEST(OscillatingPlate, PeriodConvergesTowardsThinPlateTheory) {
  const double t_ref = thin_plate_period_s();
  ASSERT_NEAR(t_ref, 0.254, 0.002);
  const PlateRun coarse = run_plate(4, 0.02, 1);
  const PlateRun run = run_plate(6, 0.02, 1);
  const EnergyLedger& e = run.energy;
  const double mech_drift = std::abs(e.kinetic_j_per_m + e.elastic_j_per_m - e.initial_kinetic_j_per_m -
                                     e.initial_elastic_j_per_m) / e.initial_kinetic_j_per_m;
  std::printf("plate: period N=4 %.4f s, N=6 %.4f s, thin-plate %.4f s (ratio %.3f); ledger imbalance %.2e, "
              "mechanical energy drift %.2e, W_art/KE0 %.2e\n",
              coarse.period_s, run.period_s, t_ref, run.period_s / t_ref, e.imbalance, mech_drift,
              e.artificial_j_per_m / e.initial_kinetic_j_per_m);
  EXPECT_NEAR(run.period_s / t_ref, 1.0, 0.2);
  EXPECT_LT(std::abs(run.period_s - t_ref), std::abs(coarse.period_s - t_ref));  // converging
  // Elastic case: energy conserved: the ledger (kinetic + elastic + artificial dissipation)
  // balances to < 1 %, and the mechanical energy itself stays within 1.5 % over half a period.
  EXPECT_LT(e.imbalance, 0.01);
  EXPECT_LT(mech_drift, 0.015);
}

}  // namespace
}  // namespace sphcut::sph
