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
  r.tool_faces = {{"rake_face", r.fc_n_per_mm - 0.5 * dx, r.ft_n_per_mm}, {"clearance_face", 0.5 * dx, 0}};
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
  // each level's clearance-face share of Fc (the fake's 0.5 dx N/mm) is listed
  EXPECT_NE(text.find("Fc_flank"), std::string::npos) << text;
  EXPECT_DOUBLE_EQ(t.rows[0].fc_clearance_face_n_per_mm, 0.5 * 100 / 4);
  EXPECT_NE(convergence_table_json(t).find("\"fc_clearance_face_n_per_mm\": 12.5"), std::string::npos);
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

namespace {
// The fake solver plus a realisation-dependent offset: seed k adds (-1)^(k+1) (k + 1) N/mm to Fc,
// so realisations 0..3 add -1, +2, -3, +4; Ft and hc get the same offset scaled by 0.5 and 0.25.
double offset(int seed) { return (seed % 2 == 0 ? -1.0 : 1.0) * (seed + 1); }
sph::OrthogonalResult noisy_fake(const sph::OrthogonalSpec& s) {
  auto r = fake(s);
  r.fc_n_per_mm += offset(s.realisation_seed);
  r.ft_n_per_mm += 0.5 * offset(s.realisation_seed);
  r.chip_thickness_um += 0.25 * offset(s.realisation_seed);
  return r;
}
}  // namespace

TEST(ConvergenceStudy, EnsembleLevelsCarryTheMeanAndStandardErrorOfTheirRealisations) {
  ConvergenceEnsemble e;
  e.realisations = 4, e.threads = 2;
  const auto t = run_convergence(base_spec(), {8, 16}, 0.05, noisy_fake, {}, e);
  ASSERT_EQ(t.rows.size(), 2u);
  // Offsets -1, +2, -3, +4: mean 0.5, sample variance (2.25 + 2.25 + 12.25 + 12.25) / 3 = 29/3.
  const double mean = 0.5, se = std::sqrt(29.0 / 3.0) / 2.0;
  for (const auto& r : t.rows) {
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.realisations, 4);
    const double dx = 100 / r.particles_per_feed;
    EXPECT_NEAR(r.fc_n_per_mm, 200 * (1 + 0.002 * dx * dx) + mean, 1e-9);
    EXPECT_NEAR(r.fc_se_n_per_mm, se, 1e-9);
    EXPECT_NEAR(r.ft_se_n_per_mm, 0.5 * se, 1e-9);
    EXPECT_NEAR(r.hc_se_um, 0.25 * se, 1e-9);
    EXPECT_NEAR(r.wall_s, 4 * std::pow(r.particles_per_feed, 3) * 1e-3, 1e-12);  // the level's cost: 4 runs
  }
  // The coarse level's error noise: the two levels' standard errors added in quadrature, over the finest.
  EXPECT_NEAR(t.rows[0].fc_err_noise, std::sqrt(2.0) * se / t.rows[1].fc_n_per_mm, 1e-12);
  EXPECT_EQ(t.rows[1].fc_err_noise, 0);  // the finest against itself
  // The same numbers with one run at a time: the answer does not depend on the concurrency.
  e.threads = 1;
  const auto serial = run_convergence(base_spec(), {8, 16}, 0.05, noisy_fake, {}, e);
  EXPECT_EQ(serial.rows[0].fc_n_per_mm, t.rows[0].fc_n_per_mm);
  EXPECT_EQ(serial.rows[0].ft_se_n_per_mm, t.rows[0].ft_se_n_per_mm);
}

TEST(ConvergenceStudy, NoiseKeepsALevelOutOfTheRecommendation) {
  // Two levels, the finest at 100 N/mm, the coarse one 3 % off. Without noise it is within 5 %;
  // with a relative noise of 1.5 % (3 % + 2 x 1.5 % = 6 %) it is not.
  std::vector<ConvergenceRow> rows(2);
  const double ppf[] = {6, 12}, fc[] = {103, 100};
  for (int i = 0; i < 2; ++i) {
    rows[i].ok = true, rows[i].particles_per_feed = ppf[i], rows[i].dx_um = 100 / ppf[i];
    rows[i].wall_s = ppf[i], rows[i].fc_n_per_mm = fc[i], rows[i].ft_n_per_mm = 50, rows[i].chip_thickness_um = 80;
  }
  const auto quiet = analyse_convergence(rows, 0.05);
  ASSERT_GE(quiet.recommended, 0);
  EXPECT_DOUBLE_EQ(quiet.rows[quiet.recommended].particles_per_feed, 6);
  for (auto& r : rows) r.realisations = 3, r.fc_se_n_per_mm = 1.5 / std::sqrt(2.0);  // hypot = 1.5 N/mm
  const auto noisy = analyse_convergence(rows, 0.05);
  EXPECT_NEAR(noisy.rows[0].fc_err_noise, 0.015, 1e-12);
  EXPECT_EQ(noisy.recommended, -1);
  EXPECT_NE(convergence_table_text(noisy).find("over 3 realisations"), std::string::npos);
}

TEST(ConvergenceStudy, AFailedRealisationMarksItsLevelAndTheOthersGoOn) {
  ConvergenceEnsemble e;
  e.realisations = 2;
  const auto t = run_convergence(base_spec(), {5, 8, 16}, 0.05, noisy_fake, {}, e);  // fake throws at ppf 5
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_FALSE(t.rows[0].ok);
  EXPECT_NE(t.rows[0].error.find("fake blow-up"), std::string::npos);
  EXPECT_TRUE(t.rows[1].ok);
  EXPECT_TRUE(t.rows[2].ok);
}

TEST(ConvergenceStudy, RejectsABadEnsembleByName) {
  ConvergenceEnsemble e;
  e.realisations = 0;
  try {
    run_convergence(base_spec(), {4, 8}, 0.05, fake, {}, e);
    FAIL() << "realisations 0 accepted";
  } catch (const InvalidArgument& ex) {
    EXPECT_NE(std::string(ex.what()).find("realisations"), std::string::npos);
  }
  e.realisations = 2, e.threads = -1;
  EXPECT_THROW(run_convergence(base_spec(), {4, 8}, 0.05, fake, {}, e), InvalidArgument);
  e.threads = 0;
  auto last = base_spec();
  last.realisation_seed = 2147483647;  // the largest seed: a second realisation would pass it
  EXPECT_THROW(run_convergence(last, {4, 8}, 0.05, fake, {}, e), InvalidArgument);
}
