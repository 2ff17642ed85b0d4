#pragma once
// Closed-loop run of a local planner in a scene: at every control period the simulated
// LiDAR scans the obstacle field, the planner answers, and the unicycle integrates the
// command with its acceleration limits. Measures what the planner benchmark reports.

#include <cstddef>
#include <vector>

#include "airground/control/evaluation/planner_scenes.h"
#include "airground/control/ground/scan_simulator.h"
#include "airground/control/ground/unicycle_model.h"
#include "airground/control/planners/local_planner.h"

namespace airground::control {

struct EpisodeParams {
  double simulation_step = 0.02;  ///< unicycle integration step [s]; the planner runs every window control_period
  double time_limit = 120.0;      ///< an episode not at the goal by then fails [s]
  UnicycleParams robot;           ///< the simulated base
  ScanSimulatorParams lidar;      ///< the simulated LiDAR (noise-free by default)
  /// Measure each computeVelocity call: wall time (steady clock) and the calling thread's
  /// CPU time (unaffected by other processes on a busy machine).
  bool time_cycles = false;
};

struct EpisodeResult {
  bool success = false;            ///< the planner reported the goal reached
  bool collision = false;          ///< the robot's disc overlapped an obstacle (the episode stops)
  double time_to_goal = 0.0;       ///< simulated [s], when success
  double path_length = 0.0;        ///< [m]
  double min_clearance = 0.0;      ///< smallest gap between the robot's disc and an obstacle [m]
  std::vector<std::size_t> cycle_evaluations;  ///< cost evaluations of every cycle
  std::vector<double> cycle_seconds;           ///< wall time of every cycle, when time_cycles
  std::vector<double> cycle_cpu_seconds;       ///< thread CPU time of every cycle, when time_cycles
};

/// The robot's disc is the planner's window robot_radius (without the safety margin).
EpisodeResult runPlannerEpisode(const LocalPlanner& planner, const PlannerScene& scene,
                                const EpisodeParams& params = {});

}  // namespace airground::control
