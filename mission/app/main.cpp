// airground: one program, git-style subcommands. Each library registers its own
// subcommands; this file only wires them together.

#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "airground/core/result.h"
#include "airground/core/version.h"

#include "calib_commands.h"
#include "dataset_commands.h"
#include "mission_commands.h"
#include "control_commands.h"
#include "live_commands.h"
#include "perception_commands.h"

namespace {

/// "airground detect", "airground calib intrinsics": the subcommands parsed so far.
std::string commandPath(CLI::App& app) {
  std::string path = "airground";
  for (CLI::App* a = &app; !a->get_subcommands().empty();) {
    a = a->get_subcommands().front();
    path += " " + a->get_name();
  }
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"airground — cooperative air-ground target search"};
  // The version, then the dependencies' (the ones airground was built against).
  app.set_version_flag("--version", std::string("airground ") + airground::kVersion + "\n" +
                                        airground::kDependencyVersions);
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
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // A bad argument: one line naming the command, and the exit code of bad input.
    std::cerr << commandPath(app) << ": " << airground::oneLine(e.what()) << " (see --help)\n";
    return 2;
  } catch (const std::exception& e) {
    // The commands report bad input themselves; this is the last guard against a library
    // throwing on something they did not foresee: one line and a non-zero exit, no abort.
    std::cerr << "airground: " << airground::oneLine(e.what()) << "\n";
    return 2;
  }
  return exit_code;
}
