#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/study/richardson.hpp"

using namespace sphcut::study;

TEST(Richardson, RecoversOrderAndLimitOfAQuadraticSequence) {
  // f(s) = 10 + 3 s^2: order 2, limit 10, exactly.
  std::vector<Level> l;
  for (double s : {4.0, 2.0, 1.0, 0.5}) l.push_back({s, 10 + 3 * s * s});
  const auto r = richardson(l);
  ASSERT_TRUE(r.valid) << r.note;
  EXPECT_NEAR(r.observed_order, 2.0, 1e-9);
  EXPECT_NEAR(r.extrapolated, 10.0, 1e-9);
  ASSERT_EQ(r.relative_error.size(), 4u);
  EXPECT_NEAR(r.relative_error[0], 48.0 / 10.0, 1e-9);  // input order kept
  EXPECT_NEAR(r.relative_error[3], 0.75 / 10.0, 1e-9);
}

TEST(Richardson, HandlesUnequalSpacingRatios) {
  // f(s) = 5 - 2 s^1.5 on spacings 3, 2, 1.2 (ratios 1.5 and 1.67).
  std::vector<Level> l;
  for (double s : {1.2, 3.0, 2.0}) l.push_back({s, 5 - 2 * std::pow(s, 1.5)});
  const auto r = richardson(l);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.observed_order, 1.5, 1e-6);
  EXPECT_NEAR(r.extrapolated, 5.0, 1e-6);
}

TEST(Richardson, OscillatingSequenceIsNotValidAndFallsBackToTheFinest) {
  const auto r = richardson({{4, 100}, {2, 90}, {1, 95}});
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.note.empty());
  EXPECT_DOUBLE_EQ(r.extrapolated, 95);
  EXPECT_NEAR(r.relative_error[0], 5.0 / 95, 1e-12);
  EXPECT_DOUBLE_EQ(r.relative_error[2], 0);
}

TEST(Richardson, ConstantSequenceHasZeroError) {
  const auto r = richardson({{3, 7}, {2, 7}, {1, 7}});
  EXPECT_TRUE(r.valid);
  for (double e : r.relative_error) EXPECT_DOUBLE_EQ(e, 0);
}

TEST(Richardson, RejectsTooFewOrDuplicateLevels) {
  EXPECT_THROW(richardson({{2, 1}, {1, 2}}), sphcut::InvalidArgument);
  EXPECT_THROW(richardson({{2, 1}, {2, 2}, {1, 3}}), sphcut::InvalidArgument);
  EXPECT_THROW(richardson({{2, 1}, {0, 2}, {1, 3}}), sphcut::InvalidArgument);
  EXPECT_THROW(richardson({{2, NAN}, {1.5, 2}, {1, 3}}), sphcut::InvalidArgument);
}

TEST(Richardson, ErrorAgainstFinest) {
  const auto e = error_against_finest({{2, 110}, {1, 100}});
  EXPECT_NEAR(e[0], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(e[1], 0);
}
