#pragma once
// Each CLI subcommand lives in its own file under client/commands/ and registers itself here
// with a static CommandRegistrar, so adding a command touches no shared file.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace sphcut::cli {

/// Adds a subcommand (and its options and callback) to the top-level app.
using CommandSetup = std::function<void(CLI::App&)>;

/// Registers `setup` under `name`; commands are set up in name order.
struct CommandRegistrar {
  CommandRegistrar(std::string name, CommandSetup setup);
};

/// Calls every registered setup on `app`.
void setup_all_commands(CLI::App& app);

}  // namespace sphcut::cli
