// sphcut: command-line client. Every core stage runs in-process by default; commands with a
// remote form also take --server host:port.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <iostream>

#include "client/command_registry.hpp"
#include "client/decimal_options.hpp"
#include "core/common/error.hpp"
#include "core/common/version.hpp"

namespace {
// The option `flag` of the deepest parsed subcommand that has it (--threads differs per command).
const CLI::Option* parsed_option(const CLI::App& app, const std::string& flag) {
  for (const CLI::App* sub : app.get_subcommands())
    if (const CLI::Option* o = parsed_option(*sub, flag)) return o;
  return app.get_option_no_throw(flag);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphcut: SPH virtual cutting tests, cutting coefficients and milling forces"};
  app.set_version_flag("--version", std::string("sphcut ") + sphcut::kVersion);
  app.require_subcommand(1);
  sphcut::cli::setup_all_commands(app);
  sphcut::cli::require_decimal_numbers(app);
  if (const auto problem = sphcut::cli::empty_value_problem(argc, argv)) {
    std::cerr << "error: invalid argument " << *problem << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ValidationError& e) {  // a value's check (decimal_options.hpp): "--flag: why"
    std::cerr << "error: invalid argument " << e.what() << "\n";
    return 2;
  } catch (const CLI::ConversionError& e) {
    // A decimal integer that does not fit the flag's type (decimal_options.hpp checked the rest):
    // CLI11 says "Could not convert: --cases = 99999999999". Told the range its help states.
    std::string what = e.what();
    if (const auto at = what.find(": "); at != std::string::npos) what = what.substr(at + 2);
    const auto eq = what.find(" = ");
    const std::string flag = eq == std::string::npos ? "argument" : what.substr(0, eq);
    const std::string got = eq == std::string::npos ? what : what.substr(eq + 3);
    const CLI::Option* option = parsed_option(app, flag);
    const std::string range = option ? sphcut::cli::stated_range(option->get_description()) : "";
    std::cerr << "error: invalid argument " << flag << ": "
              << (range.empty() ? "out of range for this flag (see --help)" : "must be in " + range)
              << ", got " << got << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the parser's message
    return code == 0 ? 0 : 2;      // one exit code for bad input, as for the checks below
  } catch (const sphcut::InvalidArgument& e) {
    std::cerr << "error: invalid argument " << e.what() << "\n";
    return 2;
  } catch (const sphcut::NotFound& e) {
    std::cerr << "error: not found: " << e.what() << "\n";
    return 3;
  } catch (const sphcut::FailedPrecondition& e) {
    std::cerr << "error: failed precondition: " << e.what() << "\n";
    return 4;
  } catch (const sphcut::NumericalFailure& e) {
    std::cerr << "error: numerical failure: " << e.what() << "\n";
    return 5;
  } catch (const sphcut::BudgetExhausted& e) {
    std::cerr << "error: budget exhausted: " << e.what() << "\n";
    return 6;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
