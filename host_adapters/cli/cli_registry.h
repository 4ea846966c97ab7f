#pragma once
// Subcommand registry of the `furrow` tool.
//
// A command file defines `void addXCommand(CLI::App& app)` that adds its subcommand (with its
// callback) and registers it at static-initialisation time:
//
//     FURROW_CLI_COMMAND(addProfileCommand)
//
// Commands are added in name order of their registering function, so `--help` is stable.
// A callback reports bad input by throwing furrow::cli::UsageError (exit code 2); any other
// exception is reported as an error with exit code 1.
#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>

namespace furrow::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using CommandAdder = void (*)(CLI::App&);

bool registerCommand(const char* name, CommandAdder adder);
void addRegisteredCommands(CLI::App& app);

}  // namespace furrow::cli

#define FURROW_CLI_COMMAND(fn) static const bool furrow_cli_registered_##fn = ::furrow::cli::registerCommand(#fn, &fn);
