#include "mission_commands.h"

#include <limits>
#include <memory>

#include "allocation_bench.h"
#include "mission_command.h"

namespace airground::mission {

void addMissionCommands(CLI::App& app, CLI::App& bench, int& exit_code) {
  auto mission = std::make_shared<MissionCommandOptions>();
  CLI::App* run = app.add_subcommand("mission", "The cooperative air-ground mission in the simulated twin");
  run->add_option("--world", mission->world, "World file (YAML, docs/mission.md); default: the built-in reference world");
  run->add_option("--out", mission->out, "Folder for summary.json, CSV logs, plots and report.html")->capture_default_str();
  run->add_option("--planner", mission->planner, "Ground robots' local planner")
      ->check(CLI::IsMember({"gd-dwa", "dwa"}))->capture_default_str();
  run->add_option("--allocator", mission->allocator, "Task allocation")
      ->check(CLI::IsMember({"greedy", "hungarian"}))->capture_default_str();
  run->add_option("--detector", mission->detector,
                  "The UAV's marker detector, overriding the world's mission.detector (default robust)")
      ->check(CLI::IsMember({"robust", "opencv", "apriltag"}));
  run->add_option("--seed", mission->seed, "Overrides the world's seed")
      ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()));
  run->add_option("--max-wall", mission->max_wall_s,
                  "Wall-clock seconds after which the run ends (its report still written, exit 1)")
      ->check(CLI::Range(1.0, 1e6))->capture_default_str();
  run->add_flag("--realtime", mission->realtime, "Pace the simulation to the wall clock");
  run->add_flag("--quiet", mission->quiet, "No progress line");
  run->callback([mission, &exit_code] { exit_code = runMissionCommand(*mission); });

  auto missions = std::make_shared<MissionBenchOptions>();
  CLI::App* many = bench.add_subcommand("mission", "Success rate of the mission over seeded random worlds");
  many->add_option("--worlds", missions->worlds, "Random worlds to run")->check(CLI::Range(1, std::numeric_limits<int>::max()))->capture_default_str();
  many->add_option("--first-seed", missions->first_seed, "Seed of the first world")->capture_default_str();
  many->add_option("--planner", missions->planner, "Local planner")->check(CLI::IsMember({"gd-dwa", "dwa"}))->capture_default_str();
  many->add_option("--allocator", missions->allocator, "Task allocation")
      ->check(CLI::IsMember({"greedy", "hungarian"}))->capture_default_str();
  many->add_option("--detector", missions->detector, "The UAV's marker detector (default robust)")
      ->check(CLI::IsMember({"robust", "opencv", "apriltag"}));
  many->add_option("--out", missions->out, "Folder for the failed runs' reports");
  many->add_flag("--json", missions->json, "JSON output");
  many->callback([missions, &exit_code] { exit_code = runMissionBench(*missions); });

  auto table = std::make_shared<TableOneOptions>();
  CLI::App* table1 = bench.add_subcommand(
      "table1", "The paper's Table I from the twin: robust and opencv on the same world, the paper's numbers beside");
  table1->add_option("--world", table->world, "World file; default: the built-in reference world");
  table1->add_option("--out", table->out, "Folder for table1.json and table1.md");
  table1->add_flag("--json", table->json, "JSON output");
  table1->callback([table, &exit_code] { exit_code = runTableOne(*table); });

  auto budget = std::make_shared<ErrorBudgetOptions>();
  CLI::App* error_budget = bench.add_subcommand(
      "error-budget", "The mission with every error source of the world on, each alone and none: estimate error per source");
  error_budget->add_option("--world", budget->world,
                           "World file with an error_sources section; default: the built-in paper-hardware world");
  error_budget->add_option("--seeds", budget->seeds, "World seeds per configuration (seed, seed + 1, ...)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  error_budget->add_option("--out", budget->out, "Folder for error_budget.json, .csv, the bar chart and report.html")
      ->capture_default_str();
  error_budget->add_flag("--json", budget->json, "JSON on standard output instead of the table");
  error_budget->add_flag("--quiet", budget->quiet, "No progress line");
  error_budget->callback([budget, &exit_code] { exit_code = runErrorBudget(*budget); });

  auto options = std::make_shared<AllocationBenchOptions>();
  CLI::App* allocation = bench.add_subcommand(
      "allocation", "Greedy Algorithm 1 vs optimal (Hungarian) assignment: total distance and time");
  allocation->add_option("--seed", options->seed, "Seed of the random instances")->capture_default_str();
  allocation->add_option("--instances", options->instances, "Random instances compared")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))->capture_default_str();
  allocation->add_option("--max-robots", options->max_robots, "Most robots in an instance")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))->capture_default_str();
  allocation->add_option("--max-targets", options->max_targets, "Most targets in an instance")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))->capture_default_str();
  allocation->add_option("--max-size", options->max_size, "Largest n = m timed")
      ->check(CLI::Range(2, 5000))->capture_default_str();
  allocation->add_flag("--json", options->json, "JSON output");
  allocation->callback([options, &exit_code] { exit_code = runAllocationBench(*options); });
}

}  // namespace airground::mission
