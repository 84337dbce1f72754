// The energy ledger against the integrator it books: a plastic layer sheared by a rigid tool at
// three time steps. The ledger must close to far below the 2 % target at every step size. The
// elastic trial overshoots the yield surface by O(dt): the radial return removes that overshoot
// (3 G d_eps_p^2 / 2 per volume per step beyond sigma_y d_eps_p, first order in dt), and since the
// force pass's stress estimate follows the actual rate (return included), the tool never paid for
// it: the trial stores it beyond the force pass's stress power (the estimate term). Both terms
// must be first order in dt and cancel to first order, and the tool's work must then carry no
// first-order dt bias (with the elastic-trial-rate estimate it did: +3.2 % at CFL 0.3).
// That estimate (SolverOptions::stress_estimate_from_actual_rate = false, still the default) is
// checked too: the tool pays for the overshoot, and the ledger books it as the return's term.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

struct LayerRun {
  EnergyLedger e;
  long steps = 0;
};

// A 30 x 10 AA7075-T6 layer between 3 fixed rows and 3 rigid rows sliding at 50 m/s, sheared to
// a nominal 0.3: well into the plastic range (yield at ~0.01), with the default solver options.
LayerRun shear_layer(double cfl, bool actual_rate_estimate, PairPrecision precision = PairPrecision::kDouble) {
  const double dx = 2e-5;
  const int nx = 30, ny = 10;
  const Material mat = find_material("AA7075-T6");
  ParticleSet p;
  testing::add_block(p, nx, 3, dx, 0.0, 0.0, mat.density_kg_m3, ParticleKind::kFixed);
  testing::add_block(p, nx, ny, dx, 0.0, 3 * dx, mat.density_kg_m3, ParticleKind::kWorkpiece);
  testing::add_block(p, nx, 3, dx, 0.0, (3 + ny) * dx, mat.density_kg_m3, ParticleKind::kTool);
  SolverOptions opt;
  opt.cfl = cfl;
  opt.threads = 1;
  opt.stress_estimate_from_actual_rate = actual_rate_estimate;
  opt.pair_precision = precision;
  Solver solver(std::move(p), mat, opt, dx);
  const double v_top = 50.0, gap = (ny + 1) * dx;
  solver.set_tool_velocity(v_top, 0.0);
  while (v_top * solver.time_s() < 0.3 * gap) solver.step();
  return {solver.energy(), solver.steps()};
}

// Pair sums in double and in float (SolverOptions::pair_precision): the same closure.
class EnergyLedgerP : public ::testing::TestWithParam<PairPrecision> {};

TEST_P(EnergyLedgerP, ClosesOnAShearedPlasticLayerAndTheToolWorkHasNoFirstOrderDtBias) {
  const double cfls[] = {0.3, 0.15, 0.075};
  double ret_fraction[3], est_fraction[3], imbalance[3], w_ext[3], w_return[3];
  for (int k = 0; k < 3; ++k) {
    const LayerRun r = shear_layer(cfls[k], true, GetParam());
    const EnergyLedger& e = r.e;
    ret_fraction[k] = e.return_mapping_j_per_m / e.external_work_j_per_m;
    est_fraction[k] = e.estimate_j_per_m / e.external_work_j_per_m;
    imbalance[k] = e.imbalance;
    w_ext[k] = e.external_work_j_per_m;
    w_return[k] = e.return_mapping_j_per_m;
    std::printf("CFL %.3f: %ld steps, W_ext %.4f J/m, dKE %.3g, dE_el %.3g, W_p %.4g, W_return %.4g (%.3f %%), "
                "W_estimate %.4g (%.3f %%), W_art %.3g, W_contact %.3g, imbalance %.2e\n",
                cfls[k], r.steps, e.external_work_j_per_m, e.kinetic_j_per_m - e.initial_kinetic_j_per_m,
                e.elastic_j_per_m - e.initial_elastic_j_per_m, e.plastic_j_per_m, e.return_mapping_j_per_m,
                100 * ret_fraction[k], e.estimate_j_per_m, 100 * est_fraction[k], e.artificial_j_per_m,
                e.contact_j_per_m, e.imbalance);
    EXPECT_GT(e.plastic_j_per_m, 0.5 * e.external_work_j_per_m);  // the work goes into plastic flow
    EXPECT_GT(e.return_mapping_j_per_m, 0.0);                     // 3 G d_eps_p^2 / 2 > 0
    // The overshoot the return removes is the one the tool did not pay for: equal to first order,
    // so they differ by a term of relative order dt (measured 0.08-0.11 %).
    EXPECT_NEAR(e.estimate_j_per_m, e.return_mapping_j_per_m, 0.05 * e.return_mapping_j_per_m) << "CFL " << cfls[k];
  }
  for (int k = 0; k < 2; ++k) {
    // Observed order of the return's dissipation between successive halvings of dt.
    const double order = std::log2(ret_fraction[k] / ret_fraction[k + 1]);
    std::printf("return-term order between CFL %.3f and %.3f: %.2f\n", cfls[k], cfls[k + 1], order);
    EXPECT_NEAR(order, 1.0, 0.25);
  }
  // The tool's work has no first-order dt bias any more: between CFL 0.3 and 0.075 it changes by
  // far less than the return's dissipation does (measured -0.0014 against 0.198 J/m; the
  // elastic-trial-rate estimate made the tool pay for the overshoot: +0.203 against 0.186 J/m).
  const double extra_work = w_ext[0] - w_ext[2], extra_return = w_return[0] - w_return[2];
  std::printf("CFL 0.3 vs 0.075: extra tool work %.4g J/m, extra return dissipation %.4g J/m\n", extra_work,
              extra_return);
  EXPECT_LT(std::abs(extra_work), 0.1 * extra_return);
  for (int k = 0; k < 3; ++k) {
    // Closed to the integrator's and the SPH sums' own error, far below the return term itself.
    EXPECT_LT(imbalance[k], 2e-3) << "CFL " << cfls[k];
    EXPECT_LT(imbalance[k], 0.2 * ret_fraction[k]) << "CFL " << cfls[k];
  }
}

INSTANTIATE_TEST_SUITE_P(PairPrecision, EnergyLedgerP,
                         ::testing::Values(PairPrecision::kDouble, PairPrecision::kFloat),
                         [](const auto& info) { return info.param == PairPrecision::kFloat ? "float" : "double"; });

TEST(EnergyLedger, ElasticTrialRateEstimateMakesTheToolPayTheOvershootAndTheLedgerStillCloses) {
  const double cfls[] = {0.3, 0.075};
  EnergyLedger e[2];
  for (int k = 0; k < 2; ++k) {
    e[k] = shear_layer(cfls[k], false).e;
    std::printf("trial-rate estimate, CFL %.3f: W_ext %.4f J/m, W_return %.4g, W_estimate %.4g, imbalance %.2e\n",
                cfls[k], e[k].external_work_j_per_m, e[k].return_mapping_j_per_m, e[k].estimate_j_per_m,
                e[k].imbalance);
    EXPECT_LT(e[k].imbalance, 2e-3) << "CFL " << cfls[k];
    // The estimate follows the trial: it lags the trial midpoint by second-order terms only.
    EXPECT_LT(std::abs(e[k].estimate_j_per_m), 0.2 * e[k].return_mapping_j_per_m) << "CFL " << cfls[k];
  }
  // The extra tool work at the larger step is the extra return dissipation (measured +0.203
  // against 0.186 J/m): a first-order force bias.
  const double extra_work = e[0].external_work_j_per_m - e[1].external_work_j_per_m;
  const double extra_return = e[0].return_mapping_j_per_m - e[1].return_mapping_j_per_m;
  EXPECT_NEAR(extra_work, extra_return, 0.25 * extra_return);
}

}  // namespace
}  // namespace sphcut::sph
