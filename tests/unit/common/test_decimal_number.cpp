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

TEST(DecimalNumber, SaysWhetherTextIsNoNumberOrOutOfRange) {
  EXPECT_EQ(decimal_number_problem("2.5"), "");
  EXPECT_EQ(decimal_number_problem("0x8"), "must be a decimal number (e.g. 50, -2.5, 1e-3), got '0x8'");
  EXPECT_NE(decimal_number_problem("1e-400").find("out of the range of a double"), std::string::npos);
  EXPECT_NE(decimal_number_problem("-1e400").find("out of the range of a double"), std::string::npos);
  EXPECT_EQ(decimal_integer_problem("-3", false), "");
  EXPECT_EQ(decimal_integer_problem("2.5", false), "must be a decimal integer, got '2.5'");
  EXPECT_NE(decimal_integer_problem("99999999999999999999", false).find("out of range"), std::string::npos);
  // Seeds: the whole unsigned range, no sign below zero.
  EXPECT_EQ(parse_decimal_unsigned("18446744073709551615"), std::numeric_limits<unsigned long long>::max());
  EXPECT_EQ(decimal_integer_problem("18446744073709551615", true), "");
  EXPECT_NE(decimal_integer_problem("18446744073709551616", true).find("out of range"), std::string::npos);
  EXPECT_EQ(decimal_integer_problem("-1", true), "must be a decimal integer >= 0, got '-1'");
  EXPECT_FALSE(parse_decimal_unsigned("-0").has_value());
}

}  // namespace
}  // namespace sphcut
