#include "perception_commands.h"

#include "bench_detect_command.h"
#include "detect_command.h"

namespace airground::perception {

void addPerceptionCommands(CLI::App& app, CLI::App& bench, int& exit_code) {
  addDetectCommand(app, exit_code);
  addBenchDetectCommand(bench, exit_code);
}

}  // namespace airground::perception
