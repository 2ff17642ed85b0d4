#pragma once
#include <CLI/CLI.hpp>

namespace airground::perception {

/// Registers `airground detect` on app and `airground bench detect` on bench. The chosen
/// subcommand writes its exit status (0 when every input was processed) into exit_code.
void addPerceptionCommands(CLI::App& app, CLI::App& bench, int& exit_code);

}  // namespace airground::perception
