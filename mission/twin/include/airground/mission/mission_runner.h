#pragma once
// Runs one mission in the twin: builds the nodes of DESIGN.md on one in-process bus
// (sim, uav, coordinator, one ugv per ground robot, gcs), steps them with the scheduler
// until the UAV lands, the time limit or a failure, and scores the run. Nothing in here is
// random but through the world's seed, so the same inputs give the same record.

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "airground/control/planners/local_planner.h"
#include "airground/core/result.h"
#include "airground/mission/gcs_node.h"
#include "airground/mission/marker_locator.h"
#include "airground/mission/mission_summary.h"
#include "airground/mission/sim_node.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct MissionProgress {
  double simulated_s = 0.0;
  double wall_s = 0.0;
  Phase phase = Phase::kIdle;
  int targets = 0;   ///< found so far
  int reached = 0;
};

struct MissionOptions {
  std::string world_name;            ///< for the summary
  std::string planner = "gd-dwa";    ///< gd-dwa | dwa
  std::string allocator = "greedy";  ///< greedy | hungarian
  bool realtime = false;             ///< pace the simulated clock to the wall clock
  double progress_period = 1.0;      ///< simulated seconds between progress calls
  std::function<void(const MissionProgress&)> progress;
  /// When set and it becomes true (Ctrl-C, see SignalWatch), the run ends at the next
  /// scheduler step with the reason "interrupted (...)"; the record so far is returned.
  const std::atomic<bool>* interrupt = nullptr;
  /// Wall-clock seconds after which the run ends with the reason "wall-clock limit S s
  /// (...)" and the record so far, whatever the simulated time; 0: no limit.
  double wall_limit_s = 0.0;
  /// Threads that search the UAV's frames (UavParams::search_threads; 0: on the simulation's
  /// thread). Two by default: with the simulation's thread they keep both cores of a
  /// 2-core machine busy. Each needs a locator of its own (TwinCamera).
  unsigned search_threads = 2;
  /// Frames after which a frame's markers join the target list (UavParams::
  /// sighting_latency_frames): 2 (133 ms at 15 Hz), within the AR.Drone's own video latency.
  /// For a latency, the summary is the same bit for bit whatever the search threads.
  unsigned sighting_latency_frames = 2;
  /// Threads OpenCV may use inside one detection (cv::setNumThreads) while the mission runs,
  /// restored after it; 0 leaves OpenCV's setting. 1 by default: the twin's own threads
  /// already keep the cores busy, and OpenCV's worker pool only adds its hand-overs and
  /// busy-waiting (measured: about 5 % of the mission's CPU time).
  int opencv_threads = 1;
};

struct MissionResult {
  MissionRecord record;
  MissionSummary summary;
};

/// The twin's camera and vision, made from the world (renderer + perception pipeline).
struct TwinCamera {
  CameraRenderer renderer;                 ///< empty: no camera frames
  std::unique_ptr<MarkerLocator> locator;  ///< null: the UAV sees nothing
  /// More locators like `locator`, one per further search thread (MissionOptions::search_threads).
  std::vector<std::unique_ptr<MarkerLocator>> more_locators;
};

/// How the planner's commands reach the base.
enum class CommandLink {
  kLossless,  ///< in-process: every command arrives one planner period after the last
  kLossy,     ///< over DDS: one command may stay applied until the base's time-out
};

/// The local planner `name` (gd-dwa | dwa) for ground robot `g`, at the mission's planner
/// rate; over a lossy link its admissibility test holds each command for the mission's
/// command_timeout plus one period (the span of its resends). Fails naming --planner.
Result<std::unique_ptr<control::LocalPlanner>> makeLocalPlanner(const std::string& name, const UgvSpec& g,
                                                                const MissionSpec& mission,
                                                                CommandLink link = CommandLink::kLossless);

/// Fails (one line naming the option or the world field) before running when an option
/// or a parameter is invalid; a run that cannot finish ends with its reason in the summary.
Result<MissionResult> runMission(const World& world, const MissionOptions& options, TwinCamera camera);

}  // namespace airground::mission
