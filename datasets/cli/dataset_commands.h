#pragma once
#include <CLI/CLI.hpp>

namespace airground::datasets {

/// Registers `airground dataset generate|eval` on app and `airground bench render` on bench.
/// The chosen subcommand writes its exit status into exit_code.
void addDatasetsCommands(CLI::App& app, CLI::App& bench, int& exit_code);

}  // namespace airground::datasets
