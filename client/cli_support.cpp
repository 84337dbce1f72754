#include "client/cli_support.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "client/decimal_options.hpp"
#include "core/common/decimal_number.hpp"
#include "core/common/error.hpp"

namespace sphcut::cli {
namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

double parse_number(const std::string& field, const std::string& text) {
  if (const auto v = parse_decimal(text)) return *v;
  throw InvalidArgument(field, decimal_number_problem(text));
}
}  // namespace

std::map<std::string, double> parse_key_values(const std::string& flag, const std::string& text,
                                               const std::string& allowed, const std::string& switches) {
  std::map<std::string, double> out;
  std::stringstream items(text);
  std::string item;
  const std::string allowed_list = "," + allowed + ",", switch_list = "," + switches + ",";
  while (std::getline(items, item, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InvalidArgument(flag, "expected key=value, got '" + item + "' (keys: " + allowed + ")");
    const std::string key = trim(item.substr(0, eq));
    if (allowed_list.find("," + key + ",") == std::string::npos)
      throw InvalidArgument(flag, "unknown key '" + key + "' (keys: " + allowed + ")");
    if (out.count(key)) throw InvalidArgument(flag + " " + key, "is given twice");  // which would win is a guess
    const std::string value = trim(item.substr(eq + 1));
    if (switch_list.find("," + key + ",") == std::string::npos) {
      out[key] = parse_number(flag + " " + key, value);
    } else if (const auto on = switch_word(value)) {
      out[key] = *on ? 1 : 0;
    } else {
      throw InvalidArgument(flag + " " + key, switch_word_problem(value));
    }
  }
  return out;
}

double require_key(const std::map<std::string, double>& values, const std::string& flag,
                   const std::string& key) {
  const auto it = values.find(key);
  if (it == values.end()) throw InvalidArgument(flag + " " + key, "is required");
  return it->second;
}

std::vector<double> parse_number_list(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    item = trim(item);
    if (item.empty()) throw InvalidArgument(flag, "has an empty item in '" + text + "' (numbers separated by commas)");
    out.push_back(parse_number(flag, item));
  }
  if (out.empty()) throw InvalidArgument(flag, "must list at least one number, e.g. 50,200,250");
  if (trim(text).back() == ',')  // getline drops the last, empty item: refused like the others
    throw InvalidArgument(flag, "has an empty item in '" + text + "' (numbers separated by commas)");
  return out;
}

std::vector<double> parse_distinct_number_list(const std::string& flag, const std::string& text) {
  const auto values = parse_number_list(flag, text);
  if (std::set<double>(values.begin(), values.end()).size() != values.size())
    throw InvalidArgument(flag, "lists a value twice in '" + text + "'");
  return values;
}

OutputFormat parse_format(const std::string& text) {
  if (text == "table") return OutputFormat::kTable;
  if (text == "json") return OutputFormat::kJson;
  if (text == "csv") return OutputFormat::kCsv;
  throw InvalidArgument("--format", "must be one of table, json, csv; got '" + text + "'");
}

OutputFormat parse_table_or_json(const std::string& text) {
  if (text == "table") return OutputFormat::kTable;
  if (text == "json") return OutputFormat::kJson;
  throw InvalidArgument("--format", "must be table or json, got '" + text + "'");
}

}  // namespace sphcut::cli
