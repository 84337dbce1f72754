#include "client/decimal_options.hpp"

#include <string>

#include "core/common/decimal_number.hpp"

namespace sphcut::cli {
namespace {

CLI::Validator decimal_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return parse_decimal(text) ? ""
                                   : "must be a decimal number (e.g. 50, -2.5, 1e-3), got '" + text + "'";
      },
      "", "decimal number");
}

CLI::Validator decimal_integer(bool non_negative) {
  return CLI::Validator(
      [non_negative](std::string& text) -> std::string {
        const auto v = parse_decimal_integer(text);
        if (!v || (non_negative && *v < 0))
          return std::string("must be a decimal integer") + (non_negative ? " >= 0" : "") + ", got '" + text +
                 "'";
        text = std::to_string(*v);  // CLI11 reads integers in base 0: no leading zero may reach it
        return "";
      },
      "", "decimal integer");
}

}  // namespace

void require_decimal_numbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type == "FLOAT")
      opt->transform(decimal_number());
    else if (type == "INT" || type == "UINT")
      opt->transform(decimal_integer(type == "UINT"));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_decimal_numbers(*sub);
}

}  // namespace sphcut::cli
