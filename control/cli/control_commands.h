#pragma once
#include <CLI/CLI.hpp>

namespace airground::control {

/// Registers `airground bench planners` and `airground bench flight` on bench. The chosen
/// subcommand writes its exit status (0 on success) into exit_code.
void addControlCommands(CLI::App& app, CLI::App& bench, int& exit_code);

}  // namespace airground::control
