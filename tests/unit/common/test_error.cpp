#include "core/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using sphcut::InvalidArgument;

TEST(Validation, NamesFieldAndRange) {
  try {
    sphcut::require_in_range("rake_deg", 95.0, -30.0, 45.0);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "rake_deg");
    EXPECT_NE(std::string(e.what()).find("[-30, 45]"), std::string::npos) << e.what();
  }
}

TEST(Validation, RejectsNonFinite) {
  EXPECT_THROW(sphcut::require_positive("feed_um", std::nan("")), InvalidArgument);
  EXPECT_THROW(sphcut::require_positive("feed_um", std::numeric_limits<double>::infinity()), InvalidArgument);
  EXPECT_THROW(sphcut::require_positive("feed_um", 0.0), InvalidArgument);
  EXPECT_NO_THROW(sphcut::require_positive("feed_um", 1e-9));
  EXPECT_NO_THROW(sphcut::require_non_negative("edge_radius_um", 0.0));
  EXPECT_THROW(sphcut::require_in_open_range("helix_deg", 90.0, -90.0, 90.0), InvalidArgument);
}
