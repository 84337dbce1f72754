// Oscillating cantilever plate (Gray, Monaghan & Swift 2001; shared/reference §4): the period of
// the first bending mode against the thin-plate value T = 2 pi / omega, and the energy ledger
// of this elastic case.
//
// Why coarse plates ran long (measured, vf = 0.01, T / T_thin): with the linear-exact
// (Randles-Libersky) gradient the one-sided neighbourhood of the surface rows gives their
// bending strain ~11 % low at 6 particles across (test_sph_quadratic_gradient.cpp), which alone
// makes the plate ~9 % slow; the artificial stress (eps 0.3) softens the tension side by
// another ~4 %; the clamp, the amplitude, XSPH and the time step move it by < 2 %.
// second_order_gradient (quadratic-exact strain and its variational momentum) removes the
// surface deficit: N=6 1.185 -> 1.091, N=8 1.12 -> 1.075 (half-period estimates; it needs
// cfl 0.15: the one-sided quadratic weights at the surface are stiffer).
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

// Interim: the coarse default-gradient plate, half-period estimate (as before the diagnosis).
TEST(OscillatingPlate, PeriodConvergesTowardsThinPlateTheory) {
  const double t_ref = thin_plate_period_s();
  ASSERT_NEAR(t_ref, 0.2536, 0.0005);
  PlateSetup setup;
  setup.vf = 0.02;
  setup.max_periods = 0.75;
  setup.particles_across = 4;
  const PlateRun coarse = run_plate(setup);
  setup.particles_across = 6;
  const PlateRun run = run_plate(setup);
  const EnergyLedger& e = run.energy;
  const double mech_drift = std::abs(e.kinetic_j_per_m + e.elastic_j_per_m - e.initial_kinetic_j_per_m -
                                     e.initial_elastic_j_per_m) / e.initial_kinetic_j_per_m;
  std::printf("plate: half-period estimate N=4 %.4f s, N=6 %.4f s, thin plate %.4f s (ratio %.3f); ledger "
              "imbalance %.2e, mechanical drift %.2e, W_art/KE0 %.2e\n",
              coarse.half_period_s, run.half_period_s, t_ref, run.half_period_s / t_ref, e.imbalance, mech_drift,
              e.artificial_j_per_m / e.initial_kinetic_j_per_m);
  EXPECT_NEAR(run.half_period_s / t_ref, 1.0, 0.2);
  EXPECT_LT(std::abs(run.half_period_s - t_ref), std::abs(coarse.half_period_s - t_ref));  // converging
  EXPECT_LT(e.imbalance, 0.01);
  EXPECT_LT(mech_drift, 0.015);
}

}  // namespace
}  // namespace sphcut::sph
