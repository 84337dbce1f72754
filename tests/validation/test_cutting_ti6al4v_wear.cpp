// Validation (label: validation): Ti6Al4V under the seed §3.2 conditions — WC tool, rake 0,
// clearance 11 deg, 60 m/min, feed 0.3 mm, simulated x10 as the seed does. New tool (edge
// radius 10 um, an assumption: the seed gives none) against a worn one (flank wear land
// VB = 200 um at 0 deg, from the SEM picture's scale; also an assumption). Expected (seed,
// experiment): a segmented chip; wear raises the feed force ~90 % and the cutting force ~20 %.
#include <gtest/gtest.h>

#include "tests/validation/cutting_validation_common.hpp"

using namespace sphcut;

TEST(CuttingValidation, Ti6Al4VSegmentedChipAndWornFlankRaisesFeedForceMost) {
  sph::OrthogonalSpec s;
  s.material_name = "Ti6Al4V";
  s.feed_um = 300;
  s.rake_deg = 0;
  s.clearance_deg = 11;
  s.edge_radius_um = 10;
  s.speed_m_per_s = 1.0;
  s.velocity_scale = 10;
  s.particles_per_feed = validation::validation_particles_per_feed();
  s.threads = validation::validation_threads();
  s.solver = validation::validation_solver_options();
  sph::RunControl c;
  c.png_path = std::string(SPHCUT_BINARY_DIR) + "/validation_ti6al4v_new_chip.png";
  const auto fresh = sph::run_orthogonal(s, c);
  validation::report("Ti6Al4V new tool", fresh);
  s.wear_land_um = 200;
  c.png_path = std::string(SPHCUT_BINARY_DIR) + "/validation_ti6al4v_worn_chip.png";
  const auto worn = sph::run_orthogonal(s, c);
  validation::report("Ti6Al4V worn VB=200um", worn);
  const double dfc = worn.fc_n_per_mm / fresh.fc_n_per_mm - 1, dft = worn.ft_n_per_mm / fresh.ft_n_per_mm - 1;
  std::printf("[cutting] Ti6Al4V wear: Fc %+.0f %%, Ft %+.0f %% (experiment +20 %%, +90 %%; seed SPH +10 %%, +95 %%)\n",
              100 * dfc, 100 * dft);
  EXPECT_EQ(fresh.chip_type, "segmented");
  EXPECT_GT(fresh.fc_n_per_mm, 0);
  EXPECT_GT(dft, 0.3);       // wear raises the feed force strongly
  EXPECT_GT(dft, 2 * dfc);   // and far more than the cutting force
}
