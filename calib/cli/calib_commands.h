#pragma once
#include <CLI/CLI.hpp>

namespace airground::calib {

/// Registers `airground calib intrinsics | extrinsics | synth` on app (bench: nothing yet).
/// The chosen subcommand writes its exit status (0 on success) into exit_code.
void addCalibCommands(CLI::App& app, CLI::App& bench, int& exit_code);

}  // namespace airground::calib
