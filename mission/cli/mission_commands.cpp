#include "mission_commands.h"

#include <memory>

#include "allocation_bench.h"

namespace airground::mission {

void addMissionCommands(CLI::App& /*app*/, CLI::App& bench, int& exit_code) {
  auto options = std::make_shared<AllocationBenchOptions>();
  CLI::App* allocation = bench.add_subcommand(
      "allocation", "Greedy Algorithm 1 vs optimal (Hungarian) assignment: total distance and time");
  allocation->add_option("--seed", options->seed, "Seed of the random instances")->capture_default_str();
  allocation->add_option("--instances", options->instances, "Random instances compared")
      ->check(CLI::PositiveNumber)->capture_default_str();
  allocation->add_option("--max-robots", options->max_robots, "Most robots in an instance")
      ->check(CLI::PositiveNumber)->capture_default_str();
  allocation->add_option("--max-targets", options->max_targets, "Most targets in an instance")
      ->check(CLI::PositiveNumber)->capture_default_str();
  allocation->add_option("--max-size", options->max_size, "Largest n = m timed")
      ->check(CLI::Range(2, 5000))->capture_default_str();
  allocation->add_flag("--json", options->json, "JSON output");
  allocation->callback([options, &exit_code] { exit_code = runAllocationBench(*options); });
}

}  // namespace airground::mission
