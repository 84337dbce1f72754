#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "core/common/error.hpp"
#include "core/study/characterisation.hpp"
#include "core/study/skip_study.hpp"

using namespace sphcut;
using namespace sphcut::study;

namespace {
// A fake SPH run obeying the seed's lines: Fc = 15 + 1744.4 h, Ft = 29 + 1397.6 h (N/mm, h mm)
// and chip ratio tan(33.7 deg).
sph::OrthogonalResult seed_lines(const sph::OrthogonalSpec& s) {
  const double h = s.feed_um * 1e-3;
  sph::OrthogonalResult r;
  r.fc_n_per_mm = 15 + 1744.4 * h;
  r.ft_n_per_mm = 29 + 1397.6 * h;
  r.chip_thickness_um = s.feed_um / std::tan(33.7 * M_PI / 180);
  r.particles = 1000, r.steps = 100;
  return r;
}
}  // namespace

// With the fit on the chip's forces, a flank force that grows with the feed (as the particle
// contact's does at a fixed ppf: 0.4 Fc-like share, here 600 h + 10 N/mm) is left out and the seed's
// lines come back exactly; fitted to the total it raises the slopes.
TEST(Characterisation, ChipForceFitLeavesTheFlankOut) {
  auto with_flank = [](const sph::OrthogonalSpec& s) {
    sph::OrthogonalResult r = seed_lines(s);
    const double h = s.feed_um * 1e-3, flank_fc = 10 + 600 * h, flank_ft = 5 + 300 * h;
    r.tool_faces = {{"rake_face", r.fc_n_per_mm - 1, r.ft_n_per_mm - 2},
                    {"cutting_edge", 1, 2},
                    {"clearance_face", flank_fc, flank_ft}};
    r.fc_n_per_mm += flank_fc, r.ft_n_per_mm += flank_ft;
    return r;
  };
  CharacterisationOptions chip;
  chip.fit_forces = "chip";
  const auto c = time_characterisation(seed_characterisation_spec(), {50, 200, 250}, with_flank, chip);
  EXPECT_NEAR(c.fit.ktc_n_per_mm2, 1744.4, 1e-6);
  EXPECT_NEAR(c.fit.kfc_n_per_mm2, 1397.6, 1e-6);
  EXPECT_NEAR(c.fit.kte_n_per_mm, 15, 1e-6);
  EXPECT_NEAR(c.fit.shear_angle_deg, 33.7, 1e-6);
  ASSERT_EQ(c.flank_fc_n_per_mm.size(), 3u);
  EXPECT_NEAR(c.flank_fc_n_per_mm[1], 10 + 600 * 0.2, 1e-9);
  EXPECT_NEAR(c.flank_ft_n_per_mm[2], 5 + 300 * 0.25, 1e-9);
  EXPECT_NE(characterisation_text(c).find("fitted to the chip's forces"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(characterisation_json(c))["fit_forces"], "chip");
  const auto total = time_characterisation(seed_characterisation_spec(), {50, 200, 250}, with_flank);
  EXPECT_NEAR(total.fit.ktc_n_per_mm2, 1744.4 + 600, 1e-6);
  EXPECT_TRUE(total.flank_fc_n_per_mm.empty());
  // an unknown choice, and a chip fit over runs without the split, are refused by name
  CharacterisationOptions bad;
  bad.fit_forces = "rake";
  try {
    time_characterisation(seed_characterisation_spec(), {50, 200}, with_flank, bad);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "fit_forces");
  }
  try {
    time_characterisation(seed_characterisation_spec(), {50, 200}, seed_lines, chip);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "fit_forces");
  }
}

TEST(Characterisation, FitsTheSeedCoefficientsFromExactLines) {
  const auto t = time_characterisation(seed_characterisation_spec(), {50, 200, 250}, seed_lines);
  ASSERT_EQ(t.runs.size(), 3u);
  EXPECT_NEAR(t.fit.kte_n_per_mm, 15, 1e-6);
  EXPECT_NEAR(t.fit.kre_n_per_mm, 29, 1e-6);
  EXPECT_NEAR(t.fit.shear_angle_deg, 33.7, 1e-6);
  // Seed Table 5: tau_s 375 MPa, beta_a 38.7 deg (reference §3 hand values invert to these).
  EXPECT_NEAR(t.fit.shear_stress_mpa, 375, 1.0);
  EXPECT_NEAR(t.fit.friction_angle_deg, 38.7, 0.05);
  EXPECT_NE(characterisation_text(t).find("Kte 15.00"), std::string::npos);
}

TEST(Characterisation, NeedsTwoDistinctFeeds) {
  try {
    time_characterisation(seed_characterisation_spec(), {50, 50}, seed_lines);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "feeds_um");
  }
}

TEST(SkipStudy, ReportsSpeedupAndRelativeChangeAgainstTheBase) {
  auto base = seed_characterisation_spec();
  auto variants = default_skip_variants(base);
  ASSERT_EQ(variants.size(), 12u);  // + steady-stop x2, active zone x3, defaults, noise (test_skip_study)
  EXPECT_EQ(variants[1].spec.velocity_scale, 10);
  EXPECT_EQ(variants[2].spec.mass_scale, 4);
  EXPECT_NEAR(variants[3].spec.cut_length_mm, 2 * 10 * 50e-3, 1e-12);  // 10 feeds > 40 dx at ppf 6
  EXPECT_EQ(variants[4].spec.conduction, "off");  // Pe 10.4 < 100: "auto" conducts in the base
  // Fake: cost ~ steps ~ 1 / (velocity_scale sqrt(mass_scale)); Fc up 3 % with velocity scaling.
  auto fake = [](const sph::OrthogonalSpec& s) {
    sph::OrthogonalResult r;
    r.wall_s = 100 / (s.velocity_scale * std::sqrt(s.mass_scale));
    r.particles = 1000, r.steps = long(r.wall_s * 100);
    r.fc_n_per_mm = 100 * (s.velocity_scale > 1 ? 1.03 : 1.0);
    r.ft_n_per_mm = 50, r.chip_thickness_um = 80;
    if (s.conduction == "off") throw NumericalFailure("fake");
    return r;
  };
  variants = run_skip_study(variants, fake);
  EXPECT_NEAR(variants[1].speedup, 10, 1e-12);
  EXPECT_NEAR(variants[1].wall_speedup, 10, 1e-12);
  EXPECT_NEAR(variants[1].fc_change, 0.03, 1e-12);
  EXPECT_NEAR(variants[2].speedup, 2, 1e-12);
  EXPECT_DOUBLE_EQ(variants[2].fc_change, 0);
  EXPECT_FALSE(variants[4].ok);
  EXPECT_NE(skip_study_text(variants).find("FAILED: fake"), std::string::npos);
}

TEST(SkipStudy, PecletNumberOfTheSeedCut) {
  // AA7075-T6: alpha = 130 / (2810 * 960) = 4.82e-5 m2/s; v h / alpha = 10 * 50e-6 / alpha = 10.4.
  auto s = seed_characterisation_spec();
  EXPECT_NEAR(cutting_peclet_number(s), 10 * 50e-6 / (130.0 / (2810 * 960)), 1e-9);
}

namespace {
// Seed r of the ensemble shifts Ft by (r - 1) x 10 N/mm and Fc by (r - 1) x 4 N/mm: for seeds
// 0, 1, 2 the mean is the seed line, the sample sd 10 (4) and the standard error 10 / sqrt(3).
sph::OrthogonalResult seeded_lines(const sph::OrthogonalSpec& s) {
  auto r = seed_lines(s);
  r.ft_n_per_mm += 10.0 * (s.realisation_seed - 1);
  r.fc_n_per_mm += 4.0 * (s.realisation_seed - 1);
  return r;
}
}  // namespace

TEST(EnsembleStat, MeanSdAndStandardErrorAgainstHandValues) {
  const auto s = ensemble_stat({1, 2, 3, 4});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3), 1e-14);          // sum of squares 5, n - 1 = 3
  EXPECT_NEAR(s.stderr_, std::sqrt(5.0 / 3) / 2, 1e-14);  // sd / sqrt(4)
  EXPECT_TRUE(std::isnan(ensemble_stat({7}).stderr_));    // one realisation has no spread
  EXPECT_THROW(ensemble_stat({}), InvalidArgument);
}

TEST(EnsembleStat, ChipThicknessMeanLeavesOutRunsThatMeasuredNoChip) {
  const auto s = ensemble_stat_of_measured({100, 0, 110});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 105);  // not 70: a 0 is "no chip measured", not a thin chip
  const auto none = ensemble_stat_of_measured({0, 0});
  EXPECT_EQ(none.n, 0);
  EXPECT_EQ(none.mean, 0);
  EXPECT_TRUE(std::isnan(none.stderr_));
}

TEST(Characterisation, AFeedWithoutAMeasuredChipTakesTheOthersChipRatio) {
  // A short cut at the small feed ends before its chip leaves the primary zone (hc = 0).
  auto short_small_feed = [](const sph::OrthogonalSpec& s) {
    auto r = seed_lines(s);
    if (s.feed_um < 100) r.chip_thickness_um = 0;
    return r;
  };
  const auto t = time_characterisation(seed_characterisation_spec(), {50, 200, 250}, short_small_feed);
  EXPECT_NEAR(t.fit.shear_angle_deg, 33.7, 1e-6);  // the two measured feeds share the seed's ratio
  EXPECT_NEAR(t.fit.kte_n_per_mm, 15, 1e-6);       // the 50 um forces still enter the lines
  EXPECT_NE(t.fit_note.find("feed 50 um measured no chip"), std::string::npos);
  EXPECT_NE(characterisation_text(t).find("note: feed 50 um"), std::string::npos);
  // No feed measured a chip: refused, not fitted with hc = 0.
  auto no_chip = [](const sph::OrthogonalSpec& s) {
    auto r = seed_lines(s);
    r.chip_thickness_um = 0;
    return r;
  };
  EXPECT_THROW(time_characterisation(seed_characterisation_spec(), {50, 200, 250}, no_chip), FailedPrecondition);
}

TEST(Characterisation, EnsembleReportsMeanAndStandardErrorPerFeedAndFitsTheMeans) {
  CharacterisationOptions o;
  o.realisations = 3;
  o.threads = 2;
  const auto t = time_characterisation(seed_characterisation_spec(), {50, 200, 250}, seeded_lines, o);
  ASSERT_EQ(t.runs.size(), 9u);
  ASSERT_EQ(t.feeds.size(), 3u);
  EXPECT_EQ(t.runs[4].feed_um, 200);
  EXPECT_EQ(t.runs[4].realisation, 1);
  const double h = 0.2;
  EXPECT_NEAR(t.feeds[1].ft_n_per_mm.mean, 29 + 1397.6 * h, 1e-9);
  EXPECT_NEAR(t.feeds[1].ft_n_per_mm.stderr_, 10 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(t.feeds[1].fc_n_per_mm.stderr_, 4 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(t.feeds[1].hc_um.stderr_, 0, 1e-9);
  // The fit on the mean forces is the seed's.
  EXPECT_NEAR(t.fit.kfc_n_per_mm2, 1397.6, 1e-6);
  EXPECT_NEAR(t.fit.shear_angle_deg, 33.7, 1e-6);
  // Each realisation's lines are parallel to the seed's (the shift is the same at every feed), so
  // the slopes have no spread and the intercepts the shift's: Kre sd 10, standard error 10/sqrt 3.
  ASSERT_EQ(t.realisation_fits.size(), 3u);
  EXPECT_NEAR(t.error.kfc_n_per_mm2.stderr_, 0, 1e-6);
  EXPECT_NEAR(t.error.kre_n_per_mm.stderr_, 10 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(t.error.kte_n_per_mm.stderr_, 4 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(t.error.shear_angle_deg.stderr_, 0, 1e-9);
  const auto text = characterisation_text(t);
  EXPECT_NE(text.find("mean +- standard error over 3 realisations"), std::string::npos);
  EXPECT_NE(text.find("estimated error"), std::string::npos);
  const auto j = nlohmann::json::parse(characterisation_json(t));
  EXPECT_EQ(j["feeds"][1]["ft_n_per_mm"]["n"], 3);
  EXPECT_NEAR(j["error"]["kre_n_per_mm"]["stderr"].get<double>(), 10 / std::sqrt(3.0), 1e-9);
  // Each run's clearance-face share is listed (zero for a run without the split).
  auto split = t;
  split.runs[0].result.tool_faces = {{"rake_face", 1, 2}, {"clearance_face", 3.5, 4.5}};
  const auto js = nlohmann::json::parse(characterisation_json(split));
  EXPECT_EQ(js["runs"][0]["clearance_face_fc_n_per_mm"], 3.5);
  EXPECT_EQ(js["runs"][0]["clearance_face_ft_n_per_mm"], 4.5);
  EXPECT_EQ(js["runs"][1]["clearance_face_fc_n_per_mm"], 0.0);
  EXPECT_NE(characterisation_text(split).find("Fc_flank"), std::string::npos);
}

TEST(Characterisation, ConcurrentRunsGiveTheSequentialNumbers) {
  // Runs that finish in reverse order of submission when run at once.
  std::mutex mu;
  std::vector<int> seeds;
  auto slow_first = [&](const sph::OrthogonalSpec& s) {
    EXPECT_EQ(s.threads, 1);  // each run gets one OpenMP thread
    std::this_thread::sleep_for(std::chrono::milliseconds(s.feed_um < 100 ? 30 : 1));
    std::lock_guard<std::mutex> lock(mu);
    seeds.push_back(s.realisation_seed);
    return seeded_lines(s);
  };
  CharacterisationOptions seq, par;
  seq.realisations = par.realisations = 3;
  seq.threads = 1;
  par.threads = 4;
  std::size_t reported = 0;
  par.on_run = [&](const CharacterisationRun&, std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 9u);
    reported = std::max(reported, done);
  };
  const auto a = time_characterisation(seed_characterisation_spec(), {50, 200, 250}, slow_first, seq);
  const auto b = time_characterisation(seed_characterisation_spec(), {50, 200, 250}, slow_first, par);
  EXPECT_EQ(reported, 9u);
  EXPECT_EQ(b.threads, 4);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].result.ft_n_per_mm, b.runs[i].result.ft_n_per_mm);
    EXPECT_EQ(a.runs[i].realisation, b.runs[i].realisation);
  }
  EXPECT_EQ(a.fit.friction_angle_deg, b.fit.friction_angle_deg);
  EXPECT_EQ(a.error.kre_n_per_mm.stderr_, b.error.kre_n_per_mm.stderr_);
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(seeds, (std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2}));
}

TEST(Characterisation, OneRealisationIsTheUnperturbedRun) {
  std::vector<int> seeds;
  auto record = [&](const sph::OrthogonalSpec& s) {
    seeds.push_back(s.realisation_seed);
    return seed_lines(s);
  };
  CharacterisationOptions o;
  o.threads = 1;
  const auto t = time_characterisation(seed_characterisation_spec(), {50, 200}, record, o);
  EXPECT_EQ(seeds, (std::vector<int>{0, 0}));
  EXPECT_TRUE(std::isnan(t.error.friction_angle_deg.stderr_));
  EXPECT_EQ(characterisation_text(t).find("estimated error"), std::string::npos);
}

TEST(Characterisation, BadEnsembleSettingsNameTheField) {
  auto expect_field = [](CharacterisationOptions o, const char* field) {
    try {
      time_characterisation(seed_characterisation_spec(), {50, 200}, seed_lines, o);
      FAIL() << field;
    } catch (const InvalidArgument& e) {
      EXPECT_EQ(e.field(), field);
      EXPECT_NE(std::string(e.what()).find("["), std::string::npos) << e.what();  // the allowed range
    }
  };
  CharacterisationOptions o;
  o.realisations = 0;
  expect_field(o, "realisations");
  o.realisations = 1001;
  expect_field(o, "realisations");
  o.realisations = 2;
  o.threads = -1;
  expect_field(o, "threads");
}

TEST(Characterisation, ARunErrorStopsTheEnsemble) {
  auto fails = [](const sph::OrthogonalSpec& s) {
    if (s.realisation_seed == 1 && s.feed_um == 200) throw NumericalFailure("blown up");
    return seed_lines(s);
  };
  CharacterisationOptions o;
  o.realisations = 2;
  o.threads = 2;
  EXPECT_THROW(time_characterisation(seed_characterisation_spec(), {50, 200}, fails, o), NumericalFailure);
}
