#include "core/common/decimal_number.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace sphcut {
namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Skips one leading sign; from_chars takes '-' but not '+'.
std::string_view unsigned_part(std::string_view text, bool& negative) {
  negative = !text.empty() && text.front() == '-';
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  return text;
}

bool all_digits(std::string_view t) {
  if (t.empty()) return false;
  for (char c : t)
    if (!is_digit(c)) return false;
  return true;
}

// The decimal grammar, checked before from_chars (which also reads "inf", "nan", "infinity").
bool decimal_shape(std::string_view t) {
  std::size_t i = 0, mantissa_digits = 0;
  while (i < t.size() && is_digit(t[i])) ++i, ++mantissa_digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && is_digit(t[i])) ++i, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const std::size_t exponent_start = i;
    while (i < t.size() && is_digit(t[i])) ++i;
    if (i == exponent_start) return false;
  }
  return i == t.size();
}

std::string got(std::string_view text) { return ", got '" + std::string(text) + "'"; }

}  // namespace

std::optional<double> parse_decimal(std::string_view text) {
  bool negative = false;
  const std::string_view t = unsigned_part(text, negative);
  if (!decimal_shape(t)) return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  // out of range: past the largest double, or so small it would read as 0
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return negative ? -v : v;
}

std::optional<long long> parse_decimal_integer(std::string_view text) {
  bool negative = false;
  const std::string_view t = unsigned_part(text, negative);
  if (!all_digits(t)) return std::nullopt;
  // Read with the sign so that the most negative value fits.
  const std::string_view signed_text = negative ? text : t;
  long long v = 0;
  const auto [end, ec] = std::from_chars(signed_text.data(), signed_text.data() + signed_text.size(), v, 10);
  if (ec != std::errc() || end != signed_text.data() + signed_text.size()) return std::nullopt;
  return v;
}

std::optional<unsigned long long> parse_decimal_unsigned(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (!all_digits(text)) return std::nullopt;
  unsigned long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 10);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string decimal_number_problem(std::string_view text) {
  if (parse_decimal(text)) return "";
  bool negative = false;
  if (decimal_shape(unsigned_part(text, negative)))
    return "is out of the range of a double (magnitude 2.3e-308 to 1.8e308, or 0)" + got(text);
  return "must be a decimal number (e.g. 50, -2.5, 1e-3)" + got(text);
}

std::string decimal_integer_problem(std::string_view text, bool non_negative) {
  bool negative = false;
  const bool digits = all_digits(unsigned_part(text, negative));
  if (non_negative) {
    if (parse_decimal_unsigned(text)) return "";
    if (digits && !negative) return "is out of range (at most 18446744073709551615)" + got(text);
    return "must be a decimal integer >= 0" + got(text);
  }
  if (parse_decimal_integer(text)) return "";
  if (digits) return "is out of range (magnitude at most 9223372036854775807)" + got(text);
  return "must be a decimal integer" + got(text);
}

}  // namespace sphcut
