#pragma once
// One node of the mission in its own process, on a DdsBus (`airground node ROLE`).
//
// Time: the `sim` node owns the simulated clock. It waits until every node of the world
// has announced itself on `airground/nodes`, then steps the twin's physics, sensors and
// camera at `rate` times real time and publishes `clock` (rosgraph_msgs/Clock, as Gazebo
// does). Every other node follows that clock as ROS 2's use_sim_time: each clock message
// runs the node's periodic tasks due up to it, on one thread, with the bus's messages
// delivered between steps. With `wall_clock` a node runs on its own steady clock instead
// (a robot next to real hardware, no sim).
//
// End: the UAV ends the mission (all targets reached, time limit, a failure) and says so on
// `mission/phase`; every node then stops; a ground robot sends a zero Twist first. The gcs
// writes the mission's record (summary.json, CSV, plots, report.html) before it exits, also
// on SIGINT/SIGTERM, with what it saw so far. A node that waits for its peers longer than
// `peer_timeout_s` says which and exits non-zero instead of hanging.

#include <atomic>
#include <cstdint>
#include <string>

#include "airground/mission/dds_bus.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct NodeProcessOptions {
  std::string role;   ///< sim | uav | coordinator | ugv | gcs
  std::string name;   ///< the node's name: a ugv's robot name; for the others their role
  std::string world_name;  ///< for the summary
  DdsOptions dds;
  double rate = 1.0;             ///< sim: simulated seconds per wall second
  double clock_rate_hz = 100.0;  ///< sim: clock messages per simulated second
  double peer_timeout_s = 30.0;  ///< wall seconds to wait for peers (or a clock) to appear
  bool wall_clock = false;       ///< run on the steady clock, not on `clock` (real robots)
  std::string planner = "gd-dwa";
  std::string allocator = "greedy";
  std::string out;  ///< gcs: the report folder (empty: no report)
  /// gcs: ends the mission after this many wall seconds, outcome wall_clock_limit, and every
  /// node stops (0: never).
  double max_wall_s = 0.0;
  bool quiet = false;
  const std::atomic<bool>* interrupt = nullptr;
  // Fault injection, for tests (as Cyclone's own Internal/Test settings): at the simulated
  // time kill_at_s the process kills itself with SIGKILL; at cut_at_s its link is cut (deaf
  // and mute) for cut_for_s wall seconds. Negative: never.
  double kill_at_s = -1.0;
  double cut_at_s = -1.0;
  double cut_for_s = 5.0;
};

/// The roles `airground node` knows, for messages: "sim, uav, coordinator, ugv, gcs".
const char* nodeRoles();

/// Fails naming the argument when the role is unknown, a ugv has no --name or a name no
/// robot of the world has, or a rate is not positive.
Status checkNodeProcessOptions(const World& world, const NodeProcessOptions& options);

/// Runs the node until the mission ends; returns the process's exit status: 0 (for the gcs:
/// the mission succeeded), 1 (the mission failed), 2 (bad input), 3 (peers never appeared
/// or were lost). Prints one line on stderr for every failure.
int runNodeProcess(const World& world, const NodeProcessOptions& options);

}  // namespace airground::mission
