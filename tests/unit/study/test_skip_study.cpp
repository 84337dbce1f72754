// The scene-economy rows of the skip study: which variants it runs, and that the active zone's
// held particle-steps count as saved work (synthetic runner, no SPH).
#include <gtest/gtest.h>

#include "core/study/characterisation.hpp"
#include "core/study/skip_study.hpp"

using namespace sphcut;
using namespace sphcut::study;

TEST(SkipStudy, EconomyVariantsAgainstAFullReferenceBase) {
  auto given = seed_characterisation_spec();
  given.velocity_scale = 10;   // real Pe 10.4 (k scaled with the velocity): "auto" computes
                               // conduction, so the flip turns it off
  given.steady_stop_tol = 0.05;  // the base is the full reference whatever the user set
  given.active_zone_feeds = 4;
  const auto v = default_skip_variants(given);
  ASSERT_EQ(v.size(), 12u);
  EXPECT_EQ(v[0].spec.steady_stop_tol, 0);
  EXPECT_EQ(v[0].spec.active_zone_feeds, 0);
  EXPECT_EQ(v[1].spec.velocity_scale, 100);
  EXPECT_EQ(v[4].spec.conduction, "off");
  EXPECT_NE(v[4].name.find("Pe 10.4"), std::string::npos);
  EXPECT_EQ(v[5].spec.steady_stop_tol, 0.05);
  EXPECT_EQ(v[6].spec.steady_stop_tol, 0.02);
  EXPECT_EQ(v[7].spec.active_zone_feeds, 2);
  EXPECT_EQ(v[8].spec.active_zone_feeds, 3);
  EXPECT_EQ(v[9].spec.active_zone_feeds, 5);
  const sph::OrthogonalSpec defaults;
  EXPECT_EQ(v[10].spec.active_zone_feeds, defaults.active_zone_feeds);
  EXPECT_EQ(v[10].spec.steady_stop_tol, defaults.steady_stop_tol);
  EXPECT_EQ(v[10].spec.conduction, defaults.conduction);
  EXPECT_NEAR(v[11].spec.solver.cfl, 0.97 * v[0].spec.solver.cfl, 1e-15);
}

TEST(SkipStudy, HeldParticleStepsAndEarlyStopsCountAsSaving) {
  auto base = seed_characterisation_spec();
  std::vector<SkipVariant> v(3);
  v[0].name = "base", v[0].spec = base;
  v[1].name = "zone", v[1].spec = base, v[1].spec.active_zone_feeds = 3;
  v[2].name = "stop", v[2].spec = base, v[2].spec.steady_stop_tol = 0.05;
  auto fake = [](const sph::OrthogonalSpec& s) {
    sph::OrthogonalResult r;
    r.particles = 1000, r.steps = s.steady_stop_tol > 0 ? 2500 : 10000, r.wall_s = 1;
    r.frozen_fraction = s.active_zone_feeds > 0 ? 0.6 : 0.0;  // 60 % of particle-steps held
    r.stopped_early = s.steady_stop_tol > 0;
    r.cut_length_run_mm = r.stopped_early ? 0.125 : 0.5;
    r.fc_n_per_mm = s.active_zone_feeds > 0 ? 98 : 100;
    r.ft_n_per_mm = 50, r.chip_thickness_um = 80;
    return r;
  };
  v = run_skip_study(v, fake);
  EXPECT_NEAR(v[1].speedup, 1 / 0.4, 1e-12);
  EXPECT_NEAR(v[1].fc_change, -0.02, 1e-12);
  EXPECT_NEAR(v[2].speedup, 4, 1e-12);
  const std::string text = skip_study_text(v);
  EXPECT_NE(text.find("0.125*"), std::string::npos);  // the early stop is marked
  EXPECT_NE(text.find("60.0%"), std::string::npos);
}
