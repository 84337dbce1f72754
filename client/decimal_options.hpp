#pragma once
// Every number flag of the CLI reads plain decimal (core/common/decimal_number.hpp), and every
// switch 0/1: CLI11 reads "0x32" as 50 for a FLOAT, "010" as 8 for an INT (base-0 strtoll), so
// `--flutes 010` had cut with 8 flutes, and a switch's "0x1" as false.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace sphcut::cli {

/// Adds the decimal check to every FLOAT, INT and UINT option of `app` and its subcommands
/// (values are handed on in canonical form, "010" as "10"; an integer past 64 bits is told the
/// range its help states), and to every switch (BOOLEAN options, flags given "=value") one that
/// takes 0/1, true/false, on/off, yes/no. Call after all options exist.
void require_decimal_numbers(CLI::App& app);

/// The first integer range a flag's help states ("[1, 16]" of "number of flutes, in [1, 16]"), or
/// "" when it states none: what a value past the flag's type is told it may be.
std::string stated_range(const std::string& help);

/// A switch's value as every switch reads it (the flags above, and --solver's switch keys): 0 or 1,
/// true/false, on/off, yes/no, in any case; nothing for another word.
std::optional<bool> switch_word(const std::string& text);

/// What a switch takes, for a message: "must be 0 or 1 (or true/false, on/off, yes/no), got 'TEXT'".
std::string switch_word_problem(const std::string& text);

/// CLI11 reads an empty value as 0 for a number ("--rake-deg ''" ran at 0 deg) and takes the next
/// argument as the value of "--flag=": no value means anything empty, so the command line is
/// refused before parsing. Returns "--flag: empty value" (or the empty word's place), or nothing.
std::optional<std::string> empty_value_problem(int argc, const char* const* argv);

}  // namespace sphcut::cli
