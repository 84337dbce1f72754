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
  if (t.empty()) return std::nullopt;
  for (char c : t)
    if (!is_digit(c)) return std::nullopt;
  // Read with the sign so that the most negative value fits.
  const std::string_view signed_text = negative ? text : t;
  long long v = 0;
  const auto [end, ec] = std::from_chars(signed_text.data(), signed_text.data() + signed_text.size(), v, 10);
  if (ec != std::errc() || end != signed_text.data() + signed_text.size()) return std::nullopt;
  return v;
}

}  // namespace sphcut
