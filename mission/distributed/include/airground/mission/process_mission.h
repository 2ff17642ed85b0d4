#pragma once
// `airground mission --processes`: the mission as one process per node on this host, over
// Cyclone DDS on loopback (no multicast). Starts gcs, coordinator, every ugv, uav and sim
// as child processes of the same program (`airground node ROLE ...`), waits for the gcs
// to write the report, then for the others to end; stops every child on Ctrl-C, SIGTERM,
// the wall-clock limit or a child that fails (SIGTERM, then SIGKILL after a grace). A
// child also dies with its parent (PR_SET_PDEATHSIG), so none is ever left behind.

#include <atomic>
#include <string>
#include <vector>

#include "airground/core/result.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct ProcessMissionOptions {
  std::string executable;  ///< the airground program (default: this one, /proc/self/exe)
  /// Arguments every child gets after `node ROLE [--name N]` (world, seed, detector,
  /// planner, allocator, domain, rate, DDS configuration).
  std::vector<std::string> common_args;
  std::string out;  ///< passed to the gcs
  std::vector<std::string> gcs_args;  ///< more arguments for the gcs only (its --max-wall)
  double wall_limit_s = 0.0;  ///< the supervisor's: every child is stopped after it (0: none)
  double grace_s = 5.0;       ///< wall seconds a child has to end before it is killed
  const std::atomic<bool>* interrupt = nullptr;
  bool quiet = false;
  /// Faults to inject (tests, docs/distributed.md): "NODE:kill@T" (the node SIGKILLs
  /// itself at simulated time T s), "NODE:restart@T" (the same, and it is started again),
  /// "NODE:cut@T+D" (its link is cut at T for D wall seconds).
  std::vector<std::string> faults;
};

/// Fails naming the --fault when a spec does not parse or names no node of the world.
Status checkFaults(const World& world, const std::vector<std::string>& faults);

/// Returns the gcs's exit status (0: the mission succeeded, 1: it failed), or 2 when a
/// child could not be started, 3 when one ended abnormally before the mission did.
int runProcessMission(const World& world, const ProcessMissionOptions& options);

}  // namespace airground::mission
