// Validation (label: validation): Al6061-T6 under the seed §3.1 conditions — 10 m/s, rake 5 deg,
// feed 250 um, edge radius 25 um (clearance not given by the seed: 7 deg). Expected: a
// continuous chip; forces of the order of reference §5 (Kienzle, +-30 %: ~264 N/mm at 0.25 mm).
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
  s.threads = validation::validation_threads();
  s.solver = validation::validation_solver_options();
  sph::RunControl c;
  c.png_path = std::string(SPHCUT_BINARY_DIR) + "/validation_al6061_chip.png";
  const auto r = sph::run_orthogonal(s, c);
  validation::report("Al6061-T6 seed 3.1", r);
  EXPECT_EQ(r.chip_type, "continuous");
  EXPECT_TRUE(r.steady_found);
  EXPECT_GT(r.fc_n_per_mm, 0.5 * 264);
  EXPECT_LT(r.fc_n_per_mm, 1.5 * 264);
  EXPECT_GT(r.ft_n_per_mm, 0);
  EXPECT_LT(r.fc_stderr_n_per_mm, 0.1 * r.fc_n_per_mm);
  EXPECT_GT(r.chip_ratio, 0.2);
  EXPECT_LT(r.chip_ratio, 1.0);
}
