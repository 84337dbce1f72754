#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_EQ(variants[2].spec.mass_scale, 100);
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
  EXPECT_NEAR(variants[2].speedup, 10, 1e-12);
  EXPECT_DOUBLE_EQ(variants[2].fc_change, 0);
  EXPECT_FALSE(variants[4].ok);
  EXPECT_NE(skip_study_text(variants).find("FAILED: fake"), std::string::npos);
}

TEST(SkipStudy, PecletNumberOfTheSeedCut) {
  // AA7075-T6: alpha = 130 / (2810 * 960) = 4.82e-5 m2/s; v h / alpha = 10 * 50e-6 / alpha = 10.4.
  auto s = seed_characterisation_spec();
  EXPECT_NEAR(cutting_peclet_number(s), 10 * 50e-6 / (130.0 / (2810 * 960)), 1e-9);
}
