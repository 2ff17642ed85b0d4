#pragma once
#include <CLI/CLI.hpp>

namespace airground::mission {

/// Registers `airground mission` on app and `airground bench allocation` on bench. The
/// chosen subcommand writes its exit status into exit_code.
void addMissionCommands(CLI::App& app, CLI::App& bench, int& exit_code);

}  // namespace airground::mission
