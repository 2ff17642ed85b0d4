#include "dataset_commands.h"

#include <memory>
#include <string>
#include <vector>

#include "render_benchmark.h"

namespace airground::datasets {

void addDatasetsCommands(CLI::App& app, CLI::App& bench, int& exit_code) {
  (void)app;
  CLI::App* render = bench.add_subcommand(
      "render", "Time the scene renderer per 320x240 frame (Google Benchmark; extra "
                "--benchmark_* options are passed through)");
  render->allow_extras();
  render->callback([render, &exit_code] { exit_code = runRenderBenchmarks(render->remaining()); });
}

}  // namespace airground::datasets
