#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/study/milling_convergence.hpp"

using namespace sphcut;
using namespace sphcut::study;

TEST(MillingConvergence, ZmapAgreesWithTheAnalyticModelOnTheSeedSlot) {
  // Z-map and analytic model on the same simple slot must agree closely (DESIGN.md §5).
  auto r = reference_milling_request();
  r.angle_step_deg = 2;
  const auto row = compare_zmap_to_analytic(r);
  EXPECT_EQ(row.steps_per_rev, 180);
  // Slot, 2 flutes, 0.15 mm/tooth, ap 2 mm, Altintas' coefficients: peak |F| of several hundred N.
  EXPECT_GT(row.peak_force_n, 300);
  EXPECT_LT(row.peak_force_n, 2000);
  EXPECT_LT(row.rms_error_over_peak, 0.05);
}

TEST(MillingConvergence, CoarseZmapCellsCostAccuracy) {
  auto r = reference_milling_request();
  r.angle_step_deg = 2;
  const auto rows = run_milling_convergence(r, {0.4, 0.04}, {});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].zmap_cell_mm, 0.4);
  EXPECT_GT(rows[0].rms_error_over_peak, rows[1].rms_error_over_peak);
}

TEST(MillingConvergence, RejectsOutOfRangeSweeps) {
  const auto r = reference_milling_request();
  try {
    run_milling_convergence(r, {5.0}, {});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "zmap_cell_mm");
  }
  EXPECT_THROW(run_milling_convergence(r, {}, {20.0}), InvalidArgument);
  EXPECT_THROW(run_milling_convergence(r, {}, {}, {0.0}), InvalidArgument);
}
