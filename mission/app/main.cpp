// airground: one program, git-style subcommands. Each library registers its own
// subcommands; this file only wires them together.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "airground/core/result.h"

#include "calib_commands.h"
#include "dataset_commands.h"
#include "mission_commands.h"
#include "control_commands.h"
#include "live_commands.h"
#include "perception_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"airground — cooperative air-ground target search"};
  app.set_version_flag("--version", AIRGROUND_VERSION);
  app.require_subcommand(1);

  CLI::App* bench = app.add_subcommand("bench", "Reproducible benchmarks (Google Benchmark)");
  bench->require_subcommand(1);

  int exit_code = 0;
  airground::perception::addPerceptionCommands(app, *bench, exit_code);
  airground::datasets::addDatasetsCommands(app, *bench, exit_code);
  airground::mission::addMissionCommands(app, *bench, exit_code);
  airground::control::addControlCommands(app, *bench, exit_code);
  airground::calib::addCalibCommands(app, *bench, exit_code);
  airground::live::addLiveCommands(app, *bench, exit_code);

  try {
    app.parse(argc, argv);  // runs the chosen subcommand's callback
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    // The commands report bad input themselves; this is the last guard against a library
    // throwing on something they did not foresee: one line and a non-zero exit, no abort.
    std::cerr << "airground: " << airground::oneLine(e.what()) << "\n";
    return 2;
  }
  return exit_code;
}
