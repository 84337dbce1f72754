// Validation (label: validation): Al6061-T6 under the seed §3.1 conditions — 10 m/s, rake 5 deg,
// feed 250 um, edge radius 25 um (clearance not given by the seed: 7 deg). Expected: a
// continuous chip; forces of the order of reference §5 (Kienzle, +-30 %: ~264 N/mm at 0.25 mm),
// as the mean and standard error of SPHCUT_VALIDATION_REALISATIONS (4) seeded realisations.
#include <gtest/gtest.h>

#include "tests/validation/cutting_validation_common.hpp"

using namespace sphcut;

TEST(CuttingValidation, Al6061SeedSection31ContinuousChip) {
  sph::OrthogonalSpec s;
  s.material_name = "Al6061-T6";
  s.feed_um = 250;
  s.rake_deg = 5;
  s.clearance_deg = 7;
  s.edge_radius_um = 25;
  s.speed_m_per_s = 10;
  // 20 feeds of cut: the forces rise for 7-10 feeds (core/study/README.md, "How long must a cut
  // be?"), so the auto length (10 feeds) leaves no steady window (steady_found false at ppf 5).
  s.cut_length_mm = 20 * s.feed_um * 1e-3;
  s.particles_per_feed = validation::validation_particles_per_feed();
  s.solver = validation::validation_solver_options();
  // An ensemble: whether one 20-feed run's force history passes the steady test is a coin flip
  // (session 8: 5 of 8 seeds found no window), so the error bar is the spread over realisations.
  const int n = validation::validation_realisations();
  ASSERT_GE(n, 2) << "the ensemble's standard error needs two realisations";
  const auto runs =
      validation::run_realisations(s, n, std::string(SPHCUT_BINARY_DIR) + "/validation_al6061_chip.png");
  for (std::size_t i = 0; i < runs.size(); ++i)
    validation::report("Al6061-T6 seed 3.1 #" + std::to_string(i), runs[i]);
  validation::report_ensemble("Al6061-T6 seed 3.1", runs);
  EXPECT_EQ(validation::count_if_chip(runs, "continuous"), n);
  const auto fc = validation::over(runs, [](const auto& r) { return r.fc_n_per_mm; });
  const auto ft = validation::over(runs, [](const auto& r) { return r.ft_n_per_mm; });
  const auto ratio = validation::over(runs, [](const auto& r) { return r.chip_ratio; });
  EXPECT_GT(fc.mean, 0.5 * 264);
  EXPECT_LT(fc.mean, 1.5 * 264);
  EXPECT_GT(ft.mean, 0);
  EXPECT_LT(fc.stderr_, 0.1 * fc.mean);  // the error bar is an error bar, not the whole signal
  EXPECT_LT(ft.stderr_, 0.3 * ft.mean);
  EXPECT_GT(ratio.mean, 0.2);
  EXPECT_LT(ratio.mean, 1.0);
}
