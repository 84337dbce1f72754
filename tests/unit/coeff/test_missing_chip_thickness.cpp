// Rows without a measured chip take the mean chip ratio of the rows that have one.
#include <gtest/gtest.h>

#include "core/coeff/missing_chip_thickness.hpp"
#include "core/common/error.hpp"

namespace sphcut::coeff {
namespace {

TEST(MissingChipThickness, FilledRowTakesTheMeanChipRatioOfTheMeasuredRows) {
  // Ratios 0.5 (0.05 / 0.1) and 0.8 (0.2 / 0.25): the 0.25 mm row gets hc = 0.25 / 0.65.
  std::vector<OrthogonalSample> rows{{0.05, 100, 90, 0.1}, {0.2, 360, 300, 0.25}, {0.25, 450, 370, 0}};
  const std::string note = fill_missing_chip_thickness(rows);
  EXPECT_NEAR(rows[2].hc_mm, 0.25 / 0.65, 1e-15);
  EXPECT_DOUBLE_EQ(rows[0].hc_mm, 0.1);  // measured rows untouched
  EXPECT_DOUBLE_EQ(rows[1].hc_mm, 0.25);
  EXPECT_NE(note.find("feed 250 um measured no chip"), std::string::npos);
  EXPECT_EQ(note.find("feed 50 um"), std::string::npos);
}

TEST(MissingChipThickness, NothingMissingLeavesTheRowsAndNoNote) {
  std::vector<OrthogonalSample> rows{{0.05, 100, 90, 0.1}, {0.2, 360, 300, 0.25}};
  EXPECT_EQ(fill_missing_chip_thickness(rows), "");
  EXPECT_DOUBLE_EQ(rows[0].hc_mm, 0.1);
  EXPECT_DOUBLE_EQ(rows[1].hc_mm, 0.25);
}

TEST(MissingChipThickness, NoMeasuredChipAtAllIsRefusedWithAHint) {
  std::vector<OrthogonalSample> rows{{0.05, 100, 90, 0}, {0.2, 360, 300, 0}};
  try {
    fill_missing_chip_thickness(rows);
    FAIL() << "expected FailedPrecondition";
  } catch (const FailedPrecondition& e) {
    EXPECT_NE(std::string(e.what()).find("cut_length_mm"), std::string::npos);
  }
}

}  // namespace
}  // namespace sphcut::coeff
