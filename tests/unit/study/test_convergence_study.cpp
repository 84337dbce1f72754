#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/common/error.hpp"
#include "core/study/convergence_study.hpp"

using namespace sphcut;
using namespace sphcut::study;

namespace {
sph::OrthogonalSpec base_spec() {
  sph::OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.feed_um = 100, s.rake_deg = 0, s.clearance_deg = 7, s.edge_radius_um = 20, s.speed_m_per_s = 10;
  return s;
}
// A fake solver converging at second order in dx: Fc = 200 (1 + 0.002 dx^2), Ft = 100 (1 - 0.003 dx^2),
// hc = 150 (1 + 0.001 dx^2) with dx in um; run time ~ ppf^3 (particles ~ ppf^2, steps ~ ppf).
sph::OrthogonalResult fake(const sph::OrthogonalSpec& s) {
  if (s.particles_per_feed == 5) throw NumericalFailure("fake blow-up");
  const double dx = s.feed_um / s.particles_per_feed, p = s.particles_per_feed;
  sph::OrthogonalResult r;
  r.fc_n_per_mm = 200 * (1 + 0.002 * dx * dx);
  r.ft_n_per_mm = 100 * (1 - 0.003 * dx * dx);
  r.chip_thickness_um = 150 * (1 + 0.001 * dx * dx);
  r.particles = long(100 * p * p), r.steps = long(1000 * p), r.wall_s = p * p * p * 1e-3;
  r.steady_found = true;
  return r;
}
}  // namespace

TEST(ConvergenceStudy, ExtrapolatesTheFakeSolverAndPicksTheCheapestLevelWithinFivePercent) {
  const auto t = run_convergence(base_spec(), {4, 5, 6, 8, 12, 16}, 0.05, fake);
  ASSERT_EQ(t.rows.size(), 6u);
  EXPECT_FALSE(t.rows[1].ok);
  EXPECT_NE(t.rows[1].error.find("fake blow-up"), std::string::npos);
  ASSERT_TRUE(t.richardson_available);
  ASSERT_TRUE(t.fc.valid);
  EXPECT_NEAR(t.fc.observed_order, 2, 1e-6);
  EXPECT_NEAR(t.fc.extrapolated, 200, 1e-6);
  EXPECT_NEAR(t.ft.extrapolated, 100, 1e-6);
  EXPECT_NEAR(t.hc.extrapolated, 150, 1e-6);
  // Estimated errors: ppf 4 (dx 25): Ft 187.5 %; ppf 8 (dx 12.5): Ft 46.9 %; ppf 12 (dx 8.33):
  // Ft 20.8 %; ppf 16 (dx 6.25): Ft 11.7 %: none within 5 %.
  EXPECT_NEAR(t.rows[5].ft_err_est, 0.003 * 6.25 * 6.25, 1e-9);
  EXPECT_EQ(t.recommended, -1);
  // Against the finest (ppf 16) the ppf-12 level differs by 0.003 (8.33^2 - 6.25^2) / (1 - 0.117).
  EXPECT_NEAR(t.rows[4].ft_err_finest, 0.003 * (100.0 / 1.44 - 39.0625) / (1 - 0.003 * 39.0625), 1e-9);
  const auto loose = analyse_convergence(t.rows, 0.25);
  ASSERT_GE(loose.recommended, 0);
  EXPECT_DOUBLE_EQ(loose.rows[loose.recommended].particles_per_feed, 12);  // cheaper than 16, both within
}

TEST(ConvergenceStudy, WithoutThreeLevelsTheFinestNeverQualifies) {
  const auto t = run_convergence(base_spec(), {12, 16}, 0.5, fake);
  EXPECT_FALSE(t.richardson_available);
  ASSERT_GE(t.recommended, 0);
  EXPECT_DOUBLE_EQ(t.rows[t.recommended].particles_per_feed, 12);
}

TEST(ConvergenceStudy, RejectsResolutionsOutOfRange) {
  try {
    run_convergence(base_spec(), {1, 4}, 0.05, fake);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "particles_per_feed");
  }
  EXPECT_THROW(run_convergence(base_spec(), {}, 0.05, fake), InvalidArgument);
}

TEST(ConvergenceStudy, ReportsTextJsonAndPng) {
  const auto t = run_convergence(base_spec(), {4, 8, 12, 16}, 0.05, fake);
  const std::string text = convergence_table_text(t);
  EXPECT_NE(text.find("observed order 2.00"), std::string::npos) << text;
  EXPECT_NE(convergence_table_json(t).find("\"recommended_particles_per_feed\": null"), std::string::npos);
  const std::string png = testing::TempDir() + "/convergence.png";
  write_convergence_png(png, t);
  std::ifstream f(png, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::remove(png.c_str());
}

TEST(ConvergenceStudy, NonMonotoneSweepNeverRecommendsTheFinestOnItsOwnSay) {
  // Fc goes down, then up: no valid extrapolation; the finest has no error estimate.
  std::vector<ConvergenceRow> rows(3);
  const double ppf[] = {4, 8, 12}, fc[] = {110, 90, 95};
  for (int i = 0; i < 3; ++i) {
    rows[i].ok = true, rows[i].particles_per_feed = ppf[i], rows[i].dx_um = 100 / ppf[i];
    rows[i].wall_s = ppf[i], rows[i].fc_n_per_mm = fc[i], rows[i].ft_n_per_mm = 50, rows[i].chip_thickness_um = 80;
  }
  const auto t = analyse_convergence(rows, 0.06);
  EXPECT_FALSE(t.fc.valid);
  ASSERT_GE(t.recommended, 0);
  EXPECT_DOUBLE_EQ(t.rows[t.recommended].particles_per_feed, 8);  // 90 vs 95: 5.3 % <= 6 %
  EXPECT_EQ(analyse_convergence(rows, 0.05).recommended, -1);
}
