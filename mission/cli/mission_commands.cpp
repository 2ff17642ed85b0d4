#include "mission_commands.h"

#include <limits>
#include <memory>

#include "airground/perception/marker_detector_factory.h"
#include "allocation_bench.h"
#include "mission_command.h"
#include "render_benchmark.h"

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
      ->check(CLI::IsMember(perception::detectorNames()));
  run->add_option("--seed", mission->seed, "Overrides the world's seed")
      ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()));
  run->add_option("--max-wall", mission->max_wall_s,
                  "Wall-clock seconds after which the run ends (its report still written, exit 1)")
      ->check(CLI::Range(1.0, 1e6))->capture_default_str();
  run->add_flag("--realtime", mission->realtime, "Pace the simulation to the wall clock");
  // The options of the distributed run need --processes: without it they would be ignored.
  CLI::Option* processes = run->add_flag("--processes", mission->processes,
                "One process per node over Cyclone DDS on loopback (docs/distributed.md); real time unless --rate");
  run->add_option("--rate", mission->rate, "With --processes: simulated seconds per wall second")
      ->check(CLI::Range(0.01, 1000.0))->capture_default_str()->needs(processes);
  run->add_option("--domain", mission->domain, "With --processes: the DDS domain (default: ROS_DOMAIN_ID, else 0)")
      ->needs(processes);
  run->add_option("--dds-config", mission->dds_config,
                  "With --processes: Cyclone DDS configuration (XML or file URI) added to the loopback one")
      ->needs(processes);
  run->add_option("--fault", mission->faults,
                  "With --processes, for tests: NODE:kill@T, NODE:restart@T or NODE:cut@T+D (T simulated s, D wall s)")
      ->needs(processes);
  run->add_flag("--quiet", mission->quiet, "No progress line");
  run->callback([mission, &exit_code] { exit_code = runMissionCommand(*mission); });

  auto node = std::make_shared<NodeCommandOptions>();
  CLI::App* one = app.add_subcommand("node", "One node of the mission in its own process, over Cyclone DDS (ROS 2 on the wire)");
  one->add_option("role", node->role, "sim | uav | coordinator | ugv | gcs")->required();
  one->add_option("--name", node->name, "The robot's name (required for a ugv: ugv0, ugv1, ...)");
  one->add_option("--world", node->world, "World file; default: the built-in reference world");
  one->add_option("--random-world", node->random_world, "Instead of --world: bench mission's random world of this seed")
      ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()));
  one->add_option("--seed", node->seed, "Overrides the world's seed")
      ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()));
  one->add_option("--detector", node->detector, "uav: the marker detector, overriding the world's")
      ->check(CLI::IsMember(perception::detectorNames()));
  one->add_option("--planner", node->planner, "ugv: local planner")->check(CLI::IsMember({"gd-dwa", "dwa"}))->capture_default_str();
  one->add_option("--allocator", node->allocator, "coordinator: task allocation")
      ->check(CLI::IsMember({"greedy", "hungarian"}))->capture_default_str();
  one->add_option("--out", node->out, "gcs: folder for summary.json, CSV logs, plots and report.html");
  one->add_option("--domain", node->domain, "DDS domain (default: ROS_DOMAIN_ID, else 0)");
  one->add_option("--dds-config", node->dds_config, "Cyclone DDS configuration, XML or file URI (default: CYCLONEDDS_URI)");
  one->add_flag("--loopback", node->loopback, "Loopback only: 127.0.0.1, no multicast");
  one->add_option("--rate", node->rate, "sim: simulated seconds per wall second")->capture_default_str();
  one->add_option("--clock-rate", node->clock_rate, "sim: clock messages per simulated second")->capture_default_str();
  one->add_option("--peer-timeout", node->peer_timeout, "Wall seconds to wait for the peers (or the clock)")->capture_default_str();
  one->add_option("--lease", node->lease, "Liveliness lease of this node's writers, seconds")
      ->check(CLI::Range(0.05, 3600.0))->capture_default_str();
  one->add_flag("--wall-clock", node->wall_clock, "Run on this computer's clock, not the sim's (next to real robots)");
  one->add_option("--remap", node->remap, "Topic remapping FROM:=TO, e.g. ugv0/scan:=scan (repeatable)");
  one->add_flag("--quiet", node->quiet, "gcs: no summary on standard output");
  one->add_option("--max-wall", node->max_wall, "gcs: end the mission after this many wall seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  one->add_option("--kill-at", node->kill_at, "Fault injection (tests): SIGKILL this process at this simulated time (s)");
  one->add_option("--cut-at", node->cut_at, "Fault injection (tests): cut this process's link at this simulated time (s)");
  one->add_option("--cut-for", node->cut_for, "Fault injection (tests): wall seconds the link stays cut")
      ->check(CLI::Range(0.01, 3600.0))->capture_default_str();
  one->callback([node, &exit_code] { exit_code = runNodeCommand(*node); });

  struct DdsBenchOptions {
    int messages = 1000;
    double rate = 100.0;
    std::int64_t domain = -1;
    bool json = false;
    bool echo = false;
    double echo_seconds = 60.0;
  };
  CLI::App* render = bench.add_subcommand(
      "render", "Time the scene renderer per 320x240 frame: the dataset presets' frames, the "
                "twin's camera frame, ViSP's vpImageSimulator as the baseline (Google Benchmark; "
                "extra --benchmark_* options are passed through)");
  render->allow_extras();
  render->callback([render, &exit_code] { exit_code = runRenderBenchmarks(render->remaining()); });

  auto dds = std::make_shared<DdsBenchOptions>();
  CLI::App* dds_bench = bench.add_subcommand(
      "dds", "Latency over Cyclone DDS on loopback: a LaserScan sim -> ugv process, its cmd_vel back (median, p99)");
  dds_bench->add_option("--messages", dds->messages, "Scans sent")->check(CLI::Range(10, 1000000))->capture_default_str();
  dds_bench->add_option("--rate", dds->rate, "Scans per second")->check(CLI::Range(1.0, 10000.0))->capture_default_str();
  dds_bench->add_option("--domain", dds->domain, "DDS domain (default: ROS_DOMAIN_ID, else 0)");
  dds_bench->add_flag("--json", dds->json, "JSON output");
  dds_bench->add_flag("--echo", dds->echo, "The ugv side (started by the bench itself)")->group("");
  dds_bench->add_option("--echo-seconds", dds->echo_seconds, "The echo's longest life")->group("");
  dds_bench->callback([dds, &exit_code] {
    exit_code = runDdsBench(dds->messages, dds->rate, dds->domain, dds->json, dds->echo, dds->echo_seconds);
  });

  auto missions = std::make_shared<MissionBenchOptions>();
  CLI::App* many = bench.add_subcommand("mission", "Success rate of the mission over seeded random worlds");
  many->add_option("--worlds", missions->worlds, "Random worlds to run")->check(CLI::Range(1, std::numeric_limits<int>::max()))->capture_default_str();
  many->add_option("--first-seed", missions->first_seed, "Seed of the first world")->capture_default_str();
  many->add_option("--planner", missions->planner, "Local planner")->check(CLI::IsMember({"gd-dwa", "dwa"}))->capture_default_str();
  many->add_option("--allocator", missions->allocator, "Task allocation")
      ->check(CLI::IsMember({"greedy", "hungarian"}))->capture_default_str();
  many->add_option("--detector", missions->detector, "The UAV's marker detector (default robust)")
      ->check(CLI::IsMember(perception::detectorNames()));
  many->add_option("--out", missions->out, "Folder for the failed runs' reports");
  many->add_flag("--json", missions->json, "JSON output");
  CLI::Option* many_processes =
      many->add_flag("--processes", missions->processes, "Each world as one process per node over Cyclone DDS on loopback");
  many->add_option("--rate", missions->rate, "With --processes: simulated seconds per wall second")
      ->check(CLI::Range(0.01, 1000.0))->capture_default_str()->needs(many_processes);
  many->add_option("--domain", missions->domain, "With --processes: the DDS domain (default: ROS_DOMAIN_ID, else 0)")
      ->needs(many_processes);
  many->add_option("--jobs", missions->jobs, "Worlds run at once on this host, each in its own process")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  many->add_option("--shard", missions->shard,
                   "K/N: only the K-th of N slices of the seeds (a Slurm array task: $SLURM_ARRAY_TASK_ID/N); "
                   "bench merge combines the slices' --json");
  many->callback([missions, &exit_code] { exit_code = runMissionBench(*missions); });

  auto files = std::make_shared<std::vector<std::string>>();
  auto merge_json = std::make_shared<bool>(false);
  CLI::App* merge = bench.add_subcommand("merge", "Combines the shards of one bench mission study (their --json) into one table");
  merge->add_option("parts", *files, "The shards' JSON files (bench mission --shard K/N --json > part_K.json)")->required();
  merge->add_flag("--json", *merge_json, "JSON output (as bench mission --json over every seed)");
  merge->callback([files, merge_json, &exit_code] { exit_code = runStudyMerge(*files, *merge_json); });

  auto table = std::make_shared<TableOneOptions>();
  CLI::App* table1 = bench.add_subcommand(
      "table1", "The paper's Table I from the twin: robust, opencv and aruco2014 (the paper's [9]) on the same world, the paper's numbers beside");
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
