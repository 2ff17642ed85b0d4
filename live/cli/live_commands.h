#pragma once
#include <CLI/CLI.hpp>

namespace airground::live {

/// Registers `airground live` on app (bench is unused: live speed is measured by its own
/// statistics). The command writes its exit status into exit_code: 0 when the run ended
/// by the end of the source or a signal, non-zero on bad input or a source given up on.
void addLiveCommands(CLI::App& app, CLI::App& bench, int& exit_code);

}  // namespace airground::live
