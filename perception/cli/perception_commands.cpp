#include "perception_commands.h"

namespace airground::perception {

void addPerceptionCommands(CLI::App& /*app*/, CLI::App& /*bench*/, int& /*exit_code*/) {
  // `detect` and `bench detect` land with the perception issue.
}

}  // namespace airground::perception
