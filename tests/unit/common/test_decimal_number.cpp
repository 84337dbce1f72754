// What counts as a number typed by a person: plain decimal, nothing the C readers also take.
#include <gtest/gtest.h>

#include <limits>

#include "core/common/decimal_number.hpp"

namespace sphcut {
namespace {

TEST(DecimalNumber, ReadsPlainDecimalNotationExactly) {
  EXPECT_EQ(parse_decimal("50"), 50.0);
  EXPECT_EQ(parse_decimal("-2.5"), -2.5);
  EXPECT_EQ(parse_decimal("+30"), 30.0);
  EXPECT_EQ(parse_decimal(".5"), 0.5);
  EXPECT_EQ(parse_decimal("5."), 5.0);
  EXPECT_EQ(parse_decimal("010"), 10.0);
  EXPECT_EQ(parse_decimal("1e-3"), 1e-3);
  EXPECT_EQ(parse_decimal("2E+7"), 2e7);
  EXPECT_EQ(parse_decimal("0.1"), 0.1);  // correctly rounded, as strtod
  EXPECT_EQ(parse_decimal("1.7976931348623157e308"), std::numeric_limits<double>::max());
}

TEST(DecimalNumber, RefusesWhatTheCReadersAlsoTake) {
  for (const char* bad :
       {"0x32", "0X1p3", "inf", "-inf", "nan",   "infinity", " 5",  "5 ",  "",      "+",      "-",
        ".",    "e5",    "5e",  "5e+",  "1.2.3", "--5",      "+-5", "5,0", "1e999", "-1e999", "50um"})
    EXPECT_FALSE(parse_decimal(bad).has_value()) << "'" << bad << "'";
}

TEST(DecimalNumber, IntegersAreReadInBaseTen) {
  EXPECT_EQ(parse_decimal_integer("010"), 10);  // strtoll(base 0) reads 8
  EXPECT_EQ(parse_decimal_integer("-3"), -3);
  EXPECT_EQ(parse_decimal_integer("+7"), 7);
  EXPECT_EQ(parse_decimal_integer("-9223372036854775808"), std::numeric_limits<long long>::min());
  for (const char* bad : {"0x10", "2.5", "1e3", "9223372036854775808", " 1", "1 ", "", "-", "+-1", "0b1"})
    EXPECT_FALSE(parse_decimal_integer(bad).has_value()) << "'" << bad << "'";
}

}  // namespace
}  // namespace sphcut
