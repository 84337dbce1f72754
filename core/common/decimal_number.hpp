#pragma once
// The one reading of a number typed by a person (CLI values, key=value lists, CSV cells): plain
// decimal notation only. The C library's readers also take hexadecimal ("0x32" read as 50),
// "inf"/"nan", leading blanks, and for integers an octal prefix ("010" read as 8 flutes), none of
// which an engineer means when typing a feed or a flute count.
#include <optional>
#include <string_view>

namespace sphcut {

/// [+-]digits[.digits][(e|E)[+-]digits] (".5" and "5." too), finite in double; nullopt otherwise.
std::optional<double> parse_decimal(std::string_view text);

/// [+-]digits in the range of long long, read in base 10 ("010" is 10); nullopt otherwise.
std::optional<long long> parse_decimal_integer(std::string_view text);

}  // namespace sphcut
