// Run time against error on real SPH runs (label validation, ~1 min on 2 cores):
// AA7075-T6, feed 50 um, rake 0, edge radius 20 um, 10 m/s with the seed's velocity scaling x10
// (thermally consistent: conductivity x10, real Péclet number 10.4, conduction on), at 3, 4 and
// 6 particles per feed. Refining must shrink the successive differences of Fc, Ft
// and chip thickness (the sweep converges), and every level must give a chip.
#include <gtest/gtest.h>

#include <cmath>

#include "core/study/characterisation.hpp"
#include "core/study/convergence_study.hpp"
#include "tests/validation/cutting_validation_common.hpp"

using namespace sphcut;
using namespace sphcut::study;

TEST(StudyConvergence, SuccessiveDifferencesShrinkWithResolution) {
  auto spec = seed_characterisation_spec();
  spec.velocity_scale = 10;
  spec.threads = 1;
  // Each level the mean of 4 seeded realisations (SPHCUT_VALIDATION_REALISATIONS): one run per level
  // moves by more than the differences between levels (Ft's sd ~20 %), so single runs cannot rank them.
  ConvergenceEnsemble ensemble;
  ensemble.realisations = validation::validation_realisations();
  ensemble.threads = validation::validation_threads();
  const auto t = run_convergence(spec, {3, 4, 6}, 0.05, {}, {}, ensemble);
  std::printf("%s", convergence_table_text(t).c_str());
  ASSERT_EQ(t.rows.size(), 3u);
  for (const auto& r : t.rows) {
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GT(r.chip_thickness_um, spec.feed_um);  // chip thicker than the uncut chip
  }
  auto shrinks = [&](auto get) {
    const double d1 = std::abs(get(t.rows[1]) - get(t.rows[0])), d2 = std::abs(get(t.rows[2]) - get(t.rows[1]));
    return d2 < d1;
  };
  EXPECT_TRUE(shrinks([](const ConvergenceRow& r) { return r.fc_n_per_mm; }));
  EXPECT_TRUE(shrinks([](const ConvergenceRow& r) { return r.ft_n_per_mm; }));
  EXPECT_TRUE(shrinks([](const ConvergenceRow& r) { return r.chip_thickness_um; }));
}
