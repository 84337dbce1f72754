#pragma once
// Small helpers shared by the CLI subcommands: key=value lists, output formats, errors.
#include <map>
#include <string>
#include <vector>

namespace sphcut::cli {

/// Parses "a=1,b=2.5" into {a:1, b:2.5}. `flag` names the option in error messages; every key
/// must be one of `allowed` (comma-separated list) and every value a finite number, except the
/// keys in `switches` (the same form), read as a switch flag is (switch_word: 0/1, true/false,
/// on/off, yes/no) into 1 or 0.
std::map<std::string, double> parse_key_values(const std::string& flag, const std::string& text,
                                               const std::string& allowed, const std::string& switches = "");

/// Returns the value for `key` or throws InvalidArgument naming `flag.key` as missing.
double require_key(const std::map<std::string, double>& values, const std::string& flag,
                   const std::string& key);

/// Parses "50,200,250" into numbers; `flag` names the option in error messages.
std::vector<double> parse_number_list(const std::string& flag, const std::string& text);
/// The same for a list of levels or feeds, each given once (twice would run, and weigh, it twice).
std::vector<double> parse_distinct_number_list(const std::string& flag, const std::string& text);

/// Output formats every command that prints results accepts via --format.
enum class OutputFormat { kTable, kJson, kCsv };
OutputFormat parse_format(const std::string& text);
/// The same for the commands that print a table or JSON only.
OutputFormat parse_table_or_json(const std::string& text);

}  // namespace sphcut::cli
