#pragma once
// The one reading of a number typed by a person (CLI values, key=value lists, CSV cells): plain
// decimal notation only. The C library's readers also take hexadecimal ("0x32" read as 50),
// "inf"/"nan", leading blanks, and for integers an octal prefix ("010" read as 8 flutes), none of
// which an engineer means when typing a feed or a flute count.
#include <optional>
#include <string>
#include <string_view>

namespace sphcut {

/// [+-]digits[.digits][(e|E)[+-]digits] (".5" and "5." too), finite and not rounded to zero in
/// double; nullopt otherwise.
std::optional<double> parse_decimal(std::string_view text);

/// [+-]digits in the range of long long, read in base 10 ("010" is 10); nullopt otherwise.
std::optional<long long> parse_decimal_integer(std::string_view text);
/// The same for digits only, in the range of unsigned long long (seeds).
std::optional<unsigned long long> parse_decimal_unsigned(std::string_view text);

/// Why `text` is not a number for parse_decimal (integer: for parse_decimal_integer /
/// parse_decimal_unsigned): "must be a decimal number (e.g. 50, -2.5, 1e-3), got 'x'" or, for
/// decimal notation past the type's range, "is out of range ..., got 'x'". Empty when it is one.
std::string decimal_number_problem(std::string_view text);
std::string decimal_integer_problem(std::string_view text, bool non_negative);

}  // namespace sphcut
