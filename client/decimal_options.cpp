#include "client/decimal_options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>
#include <regex>
#include <string>

#include "core/common/decimal_number.hpp"

namespace sphcut::cli {
namespace {

// The value handed on is the one the core's reader gives, written back exactly: CLI11 reads a
// FLOAT through long double, which can round a second time, so a flag and the same text in a
// key=value list could differ in the last bit.
CLI::Validator decimal_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto v = parse_decimal(text);
        if (!v) return decimal_number_problem(text);
        char buf[64];
        const auto res = std::to_chars(buf, buf + sizeof buf, *v);
        text.assign(buf, res.ptr);
        return "";
      },
      "", "decimal number");
}

CLI::Validator decimal_integer(bool non_negative, const std::string& range) {
  return CLI::Validator(
      [non_negative, range](std::string& text) -> std::string {
        std::optional<std::string> canonical;  // CLI11 reads integers in base 0: no leading zero may reach it
        if (non_negative) {
          if (const auto v = parse_decimal_unsigned(text)) canonical = std::to_string(*v);
        } else if (const auto v = parse_decimal_integer(text)) {
          canonical = std::to_string(*v);
        }
        // Digits past 64 bits: the flag's own range says more than the type's.
        const std::size_t sign = !text.empty() && (text[0] == '-' || text[0] == '+');
        const bool digits =
            text.size() > sign && text.find_first_not_of("0123456789", sign) == std::string::npos;
        if (!canonical && digits && !range.empty()) return "must be in " + range + ", got " + text;
        if (!canonical) return decimal_integer_problem(text, non_negative);
        text = *canonical;
        return "";
      },
      "", "decimal integer");
}

// CLI11 reads a switch's value with stoll and ignores what follows: "0x1" was false, "2" true.
CLI::Validator switch_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto on = switch_word(text);
        if (!on) return switch_word_problem(text);
        text = *on ? "1" : "0";
        return "";
      },
      "", "switch");
}

}  // namespace

std::string stated_range(const std::string& help) {
  static const std::regex range(R"([\[(]-?[0-9]+, -?[0-9]+[\])])");
  std::smatch m;
  return std::regex_search(help, m, range) ? m.str() : "";
}

std::optional<bool> switch_word(const std::string& text) {
  std::string v = text;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* yes : {"1", "true", "on", "yes"})
    if (v == yes) return true;
  for (const char* no : {"0", "false", "off", "no"})
    if (v == no) return false;
  return std::nullopt;
}

std::string switch_word_problem(const std::string& text) {
  return "must be 0 or 1 (or true/false, on/off, yes/no), got '" + text + "'";
}

void require_decimal_numbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    const bool flag = type.empty() && opt->get_expected_min() == 0;
    if (type == "FLOAT")
      opt->transform(decimal_number());
    else if (type == "INT" || type == "UINT")
      opt->transform(decimal_integer(type == "UINT", stated_range(opt->get_description())));
    else if (type == "BOOLEAN" || (flag && opt->get_name() != "--help" && opt->get_name() != "--version"))
      opt->transform(switch_value());
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_decimal_numbers(*sub);
}

std::optional<std::string> empty_value_problem(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!arg.empty()) {
      if (arg.rfind("--", 0) == 0 && arg.back() == '=')
        return arg.substr(0, arg.size() - 1) + ": empty value";
      continue;
    }
    // "--flag ''" names the flag; an empty word elsewhere is a positional argument.
    const std::string previous = i > 1 ? argv[i - 1] : "";
    if (previous.rfind("-", 0) == 0 && previous.find('=') == std::string::npos)
      return previous + ": empty value";
    return "word " + std::to_string(i) + " of the command line is empty";
  }
  return std::nullopt;
}

}  // namespace sphcut::cli
