#pragma once
// The score of one mission run, computed from the ground station's record and the world's
// ground truth: what summary.json holds. Everything but `timing` depends only on the world,
// the options and the seed, so two runs with the same inputs give the same summary.

#include <map>
#include <string>
#include <vector>

#include "airground/mission/gcs_node.h"
#include "airground/mission/world.h"

namespace airground::mission {

/// How the run was made and how it ended.
struct RunInfo {
  std::string world;      ///< world file, or "random:<seed>"
  std::string planner;    ///< gd-dwa | dwa
  std::string allocator;  ///< greedy | hungarian
  std::string detector;   ///< robust | opencv | apriltag (the world's mission.detector)
  std::uint64_t seed = 0;
  MissionOutcome outcome = MissionOutcome::kNone;
  std::string end_reason;       ///< e.g. "all targets reached", "time limit 600 s"
  bool finished = false;        ///< ended because every target's task ended
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;     ///< CPU time of the process during the run (all its threads)
  /// Where the time went: the seconds each scheduled task took on the scheduler's thread
  /// ("sim/camera", "uav/control", …, and "bus/delivery"), Scheduler::profile(); its CPU
  /// time when nothing else runs; part of `timing`.
  std::vector<std::pair<std::string, double>> task_seconds;
  /// "in-process" (the twin's one process), or "dds" (one process per node, `--processes`).
  std::string bus = "in-process";
  /// With bus "dds": the sim's pace, simulated seconds per wall second.
  double rate = 0.0;
};

struct TargetScore {
  int id = -1;
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  bool objects_in_margin = false;  ///< the world draws strokes across its margin (paper Fig. 6)
  bool detected = false;
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();
  double error_mm = 0.0;        ///< ‖estimate − truth‖
  unsigned observations = 0;
  bool reached = false;
  std::string reached_by;
  double reached_at_s = 0.0;
};

/// One row of the paper's Table I: the markers with (or without) an object in their margin,
/// how many were detected and their mean estimate error.
struct MarginGroup {
  bool objects_in_margin = false;
  int detected = 0;
  int total = 0;
  double mean_error_mm = 0.0;  ///< over the detected markers of the group; 0 when none
};

struct MissionSummary {
  RunInfo run;
  std::vector<TargetScore> targets;  ///< one per marker of the world, in world order
  std::vector<int> false_targets;    ///< ids detected that no marker of the world has
  int markers_detected = 0;
  int targets_reached = 0;
  double mean_error_mm = 0.0;        ///< over the detected markers
  double max_error_mm = 0.0;
  /// Table I: the markers without, then with, objects in their margin (a group the world
  /// does not have is left out).
  std::vector<MarginGroup> table_i;
  std::vector<std::pair<std::string, double>> phase_durations_s;  ///< in order
  double coverage_rms_m = 0.0;       ///< UAV ‖ξ − ξ_d‖ RMS during the coverage
  double reaching_rms_m = 0.0;       ///< UAV ‖ξ − ξ_d‖ RMS while tracking the UGV centroid
  std::map<std::string, double> distance_travelled_m;
  std::vector<MissionRecord::Collision> collisions;
  int allocation_rounds = 0;
  /// Every target detected and reached, no collision, and the mission finished.
  bool success = false;
};

MissionSummary summarizeMission(const MissionRecord& record, const World& world, const RunInfo& run);

/// A run's record of what it ran: the world (its name, seed, detector), planner, allocator.
RunInfo runInfo(const World& world, const std::string& world_name, const std::string& planner,
                const std::string& allocator);
/// Sets how the run ended; `finished` is the one success, every target's task ended.
void endRun(RunInfo& run, MissionOutcome outcome, std::string reason);

/// The summary as `airground mission` prints it on stdout; `out`: the report's folder.
void printMissionSummary(const MissionSummary& s, const std::string& out);

/// summary.json's text (2-space indent, keys in a fixed order).
std::string summaryJson(const MissionSummary& summary, const MissionRecord& record);

}  // namespace airground::mission
