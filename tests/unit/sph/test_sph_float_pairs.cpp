// Float pair sums (SolverOptions::pair_precision = kFloat) are safe where the double ones are:
// the solver's own renormalised velocity gradient of a linear velocity field is exact to float
// round-off at every particle, surface and corners included, on a block 50 mm from the origin
// (float positions without the per-step origin are 3e-4 dx off there, and this test fails).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/sph/solver.hpp"
#include "plate_case.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

struct GradientError {
  double worst_rel = 0;  ///< max over particles of |L - G| / |G| (symmetric part and trace)
};

// A jittered 12 x 9 elastic block at x = 50 mm moving at (10, -4) m/s plus v = G x with |G| ~ 1e5
// 1/s (shear-zone rates). One solver step: the stress (2G dev(D) dt/2) and density (-rho tr(L)
// dt/2) after it give back the symmetric part of the velocity gradient the pass computed.
GradientError one_step_gradient_error(PairPrecision precision, KernelKind kernel) {
  const double dx = 1e-5, x0 = 0.05, y0 = 0.002;
  const Material mat = testing::elastic_material(70e9, 0.33, 2700.0);
  ParticleSet p;
  testing::add_block(p, 12, 9, dx, x0, y0, mat.density_kg_m3, ParticleKind::kWorkpiece);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.15 * dx, 0.15 * dx);
  const double gxx = 0.7e5, gxy = -1.1e5, gyx = 0.4e5, gyy = -0.3e5;  // dv_i/dx_j (1/s)
  const double xc = x0 + 6 * dx, yc = y0 + 4 * dx;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x_m[i] += jitter(rng);
    p.y_m[i] += jitter(rng);
    p.vx_m_per_s[i] = 10.0 + gxx * (p.x_m[i] - xc) + gxy * (p.y_m[i] - yc);
    p.vy_m_per_s[i] = -4.0 + gyx * (p.x_m[i] - xc) + gyy * (p.y_m[i] - yc);
  }
  SolverOptions opt;
  opt.threads = 1;
  opt.kernel = kernel;
  opt.pair_precision = precision;
  opt.renormalise_min_det = 1e-6;  // corners corrected too (the default 0.05 leaves them plain SPH)
  Solver s(std::move(p), mat, opt, dx);
  const double g = mat.youngs_pa / (2.0 * (1.0 + mat.poisson));
  s.step();
  const double dt_avg = 0.5 * s.last_dt_s();  // first step: dt_prev = 0
  const ParticleSet& q = s.particles();
  const double scale = std::hypot(std::hypot(gxx, gxy), std::hypot(gyx, gyy));
  GradientError e;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double tr = -(q.rho_kg_per_m3[i] - mat.density_kg_m3) / (mat.density_kg_m3 * dt_avg);
    const double diff = (q.sxx_pa[i] - q.syy_pa[i]) / (2.0 * g * dt_avg);  // lxx - lyy
    const double dxy = q.sxy_pa[i] / (2.0 * g * dt_avg);                    // (lxy + lyx) / 2
    const double lxx = 0.5 * (tr + diff), lyy = 0.5 * (tr - diff);
    const double err = std::max({std::abs(lxx - gxx), std::abs(lyy - gyy), std::abs(dxy - 0.5 * (gxy + gyx))});
    e.worst_rel = std::max(e.worst_rel, err / scale);
  }
  return e;
}

class FloatPairsPatch : public ::testing::TestWithParam<KernelKind> {};

TEST_P(FloatPairsPatch, RenormalisedVelocityGradientOfALinearFieldIsExactToFloatRoundOff) {
  const GradientError d = one_step_gradient_error(PairPrecision::kDouble, GetParam());
  const GradientError f = one_step_gradient_error(PairPrecision::kFloat, GetParam());
  std::printf("worst |L - G| / |G| over all particles: double %.2e, float %.2e\n", d.worst_rel, f.worst_rel);
  EXPECT_LT(d.worst_rel, 1e-9);
  // Float round-off u = 6e-8 enters through the positions (relative to the grid centre: 6 dx
  // away at most, so ~6 u dx) and the velocity differences (u |v| against |G| dx: |v| = 11 m/s,
  // |G| dx = 1.4 m/s, ~8 u); each sum of ~26 pairs and the 2x2 inverse (up to ~10x at the
  // corners) amplify that by ~10-50: 1e-5 is that bound (measured 4e-7). Absolute float
  // positions (x = 50 mm = 5000 dx) give 8.6e-5 (measured) and fail here.
  EXPECT_LT(f.worst_rel, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Kernels, FloatPairsPatch,
                         ::testing::Values(KernelKind::kWendlandC2, KernelKind::kCubicSpline));

// The elastic plate (Gray, Monaghan & Swift) at the default renormalised gradient over half a
// period: energy conserved and the ledger closed as in double, and the same period to far below
// its discretisation error (float round-off is ~1e-7; the period error is percents).
TEST(FloatPairsPlate, ElasticEnergyAndPeriodAsInDouble) {
  testing::PlateRun runs[2];
  const PairPrecision precisions[] = {PairPrecision::kDouble, PairPrecision::kFloat};
  double drift[2];
  for (int k = 0; k < 2; ++k) {
    testing::PlateSetup setup;
    setup.particles_across = 8;
    setup.clamp_m = 0.01;
    setup.max_periods = 0.6;
    setup.options.pair_precision = precisions[k];
    runs[k] = testing::run_plate(setup);
    const EnergyLedger& e = runs[k].energy;
    drift[k] = std::abs(e.kinetic_j_per_m + e.elastic_j_per_m - e.initial_kinetic_j_per_m - e.initial_elastic_j_per_m) /
               e.initial_kinetic_j_per_m;
    std::printf("%s: half period x2 %.5f s (thin plate %.4f), %ld steps, %.1f s; imbalance %.3e, mechanical drift "
                "%.3e, W_art/KE0 %.3e\n",
                k ? "float" : "double", runs[k].half_period_s, testing::thin_plate_period_s(), runs[k].steps,
                runs[k].wall_s, e.imbalance, drift[k], e.artificial_j_per_m / e.initial_kinetic_j_per_m);
    ASSERT_GT(runs[k].half_period_s, 0) << "no zero crossing";
    EXPECT_LT(e.imbalance, 0.01);
    EXPECT_LT(drift[k], 0.02);
  }
  EXPECT_NEAR(runs[1].half_period_s, runs[0].half_period_s, 1e-4 * runs[0].half_period_s);
  EXPECT_NEAR(runs[1].energy.imbalance, runs[0].energy.imbalance, 1e-3);
  EXPECT_NEAR(drift[1], drift[0], 1e-3);
}

}  // namespace
}  // namespace sphcut::sph
