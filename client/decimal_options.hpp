#pragma once
// Every number flag of the CLI reads plain decimal (core/common/decimal_number.hpp): CLI11 reads
// "0x32" as 50 for a FLOAT and "010" as 8 for an INT (base-0 strtoll), so `--flutes 010` had
// cut with 8 flutes.
#include <CLI/CLI.hpp>

namespace sphcut::cli {

/// Adds the decimal check to every FLOAT, INT and UINT option of `app` and its subcommands
/// (integers are handed on in canonical form, "010" as "10"). Call after all options exist.
void require_decimal_numbers(CLI::App& app);

}  // namespace sphcut::cli
