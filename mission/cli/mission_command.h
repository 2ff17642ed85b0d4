#pragma once
// `airground mission`: one cooperative mission in the twin, written to a folder; and
// `airground bench mission`: the success rate over seeded random worlds.

#include <cstdint>
#include <string>
#include <vector>

namespace airground::mission {

struct MissionCommandOptions {
  std::string world;       ///< empty: the built-in default world
  std::string out = "mission_out";
  std::string planner = "gd-dwa";
  std::string allocator = "greedy";
  std::string detector;    ///< non-empty: overrides the world's mission.detector
  std::int64_t seed = -1;  ///< ≥ 0 overrides the world's seed
  bool realtime = false;
  bool quiet = false;      ///< no progress line
  double max_wall_s = 3600.0;  ///< wall-clock limit of the run (docs/mission.md)
  // --processes: one process per node over Cyclone DDS (docs/distributed.md).
  bool processes = false;
  double rate = 1.0;          ///< simulated seconds per wall second
  std::int64_t domain = -1;   ///< DDS domain; < 0: ROS_DOMAIN_ID (default 0)
  std::string dds_config;     ///< Cyclone XML or file URI added to the loopback configuration
  std::vector<std::string> faults;  ///< --fault NODE:kill@T | NODE:restart@T | NODE:cut@T+D
};

/// `airground node ROLE`: one node of the mission in this process, over DDS.
struct NodeCommandOptions {
  std::string role;
  std::string name;
  std::string world;
  std::string out;         ///< gcs: report folder
  std::string planner = "gd-dwa";
  std::string allocator = "greedy";
  std::string detector;
  std::int64_t seed = -1;
  std::int64_t domain = -1;  ///< < 0: ROS_DOMAIN_ID
  std::string dds_config;
  bool loopback = false;
  bool wall_clock = false;
  bool quiet = false;
  double rate = 1.0;
  double clock_rate = 100.0;
  double peer_timeout = 30.0;
  double lease = 1.0;
  std::vector<std::string> remap;  ///< FROM:=TO
  std::int64_t random_world = -1;  ///< ≥ 0: bench mission's random world of this seed
  double max_wall = 0.0;  ///< gcs: wall-clock limit of the mission (0: none)
  double kill_at = -1.0;  ///< fault injection (tests): SIGKILL itself at this simulated time
  double cut_at = -1.0;   ///< fault injection: cut the link at this simulated time…
  double cut_for = 5.0;   ///< …for this many wall seconds
};

int runNodeCommand(const NodeCommandOptions& options);

/// `airground bench dds`: the loop's latency over DDS (docs/distributed.md).
int runDdsBench(int messages, double rate_hz, std::int64_t domain, bool json, bool echo, double echo_seconds);

int runMissionCommand(const MissionCommandOptions& options);

struct MissionBenchOptions {
  int worlds = 200;
  std::uint64_t first_seed = 1;
  std::string planner = "gd-dwa";
  std::string allocator = "greedy";
  std::string detector;  ///< non-empty: overrides the random worlds' mission.detector (robust)
  std::string out;  ///< when set, each failed run's folder is written under it
  bool json = false;
  // --processes: each world as one process per node over DDS (docs/distributed.md).
  bool processes = false;
  double rate = 4.0;
  std::int64_t domain = -1;  ///< < 0: ROS_DOMAIN_ID
  int jobs = 1;        ///< worlds run at once, each in its own process
  std::string shard;   ///< "K/N": only the K-th of N slices of the seeds
};

int runMissionBench(const MissionBenchOptions& options);

/// `airground bench merge PART.json...`: the shards of one study as one run's table.
int runStudyMerge(const std::vector<std::string>& files, bool json);

struct TableOneOptions {
  std::string world;  ///< empty: the built-in default world
  std::string out;    ///< when set: table1.json and table1.md in it
  bool json = false;
};

/// `airground bench table1`: the paper's Table I from the twin, robust against opencv on
/// the same world, the paper's numbers beside. Exit 0, 2 on bad input.
int runTableOne(const TableOneOptions& options);

struct ErrorBudgetOptions {
  std::string world;  ///< empty: the built-in paper-hardware world (mission/worlds/paper_hardware.yaml)
  int seeds = 3;
  std::string out = "error_budget_out";
  bool json = false;
  bool quiet = false;
};

/// `airground bench error-budget`: exit 0, 1 when the report could not be completed
/// (gnuplot), 2 on bad input.
int runErrorBudget(const ErrorBudgetOptions& options);

}  // namespace airground::mission
