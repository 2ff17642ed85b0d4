#pragma once
// The one local-planner interface of airground (DWA and GD-DWA implement it).
//
// Contract, in the manner of Nav2's dwb_core critics:
// - Who calls: the ground robot's node, once per control cycle, every
//   DynamicWindowParams::control_period seconds, with the latest pose, the velocity the base
//   reports, the goal and the latest scan. Nothing else is called in between; a planner
//   keeps no state from one cycle to the next, so goals may change at any time.
// - Units and frames: SI. pose and goal in the inertial frame I; velocity and the returned
//   command are body velocities (v along x_B, ω about z_B); the scan is in B at pose.
//   Planners never see a map: only the scan.
// - What comes back: a command inside the dynamic window around velocity, admissible (the
//   robot can stop before the obstacles the scan shows), never NaN. status says why:
//     kMoving           a command toward the goal;
//     kGoalReached      within goal_tolerance: the command is (0, 0);
//     kNoAdmissible     no admissible velocity in the window: (0, 0), brake;
//     kInvalidInput     a non-finite pose, velocity or goal, or a scan that fails
//                       validateScan() (e.g. empty): (0, 0) and reason names the field.
// - cost_evaluations counts objective evaluations of (v, ω) pairs in this call (each one
//   predicts a trajectory), so planners can be compared at the same window discretisation.

#include <Eigen/Core>

#include <cstddef>
#include <string>

#include "airground/control/ground/lidar_scan.h"
#include "airground/control/ground/unicycle_model.h"
#include "airground/control/planners/dynamic_window.h"

namespace airground::control {

/// One cycle's inputs (see the contract above).
struct PlannerInput {
  Pose2D pose;                                   ///< robot pose in I
  VelocityCommand velocity;                      ///< current (v, ω) of the base
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  ///< goal position in I [m]
  const LidarScan* scan = nullptr;               ///< latest scan in B at pose; not owned
};

enum class PlanStatus { kMoving, kGoalReached, kNoAdmissible, kInvalidInput };

/// Human-readable name of a status ("moving", "goal_reached", …).
const char* toString(PlanStatus status);

struct PlanResult {
  VelocityCommand command;            ///< what to send to the base
  PlanStatus status = PlanStatus::kInvalidInput;
  std::size_t cost_evaluations = 0;   ///< objective evaluations spent this cycle
  std::string reason;                 ///< for kInvalidInput: the field at fault
};

class LocalPlanner {
public:
  virtual ~LocalPlanner() = default;

  /// One control cycle: checks the input, answers kGoalReached near the goal, builds the
  /// DynamicWindow and lets the implementation search it.
  PlanResult computeVelocity(const PlannerInput& input) const;

  virtual const char* name() const = 0;
  const DynamicWindowParams& windowParams() const { return window_params_; }

protected:
  explicit LocalPlanner(const DynamicWindowParams& params) : window_params_(params) {}

  /// What an implementation found in the window.
  struct Search {
    bool found = false;          ///< false: nothing admissible
    VelocityCommand command;     ///< admissible and inside the window when found
    std::size_t evaluations = 0;
  };
  /// Searches the window for the best admissible (v, ω) toward goal (in B, beyond
  /// goal_tolerance).
  virtual Search search(const DynamicWindow& window, const Eigen::Vector2d& goal_in_body) const = 0;

private:
  DynamicWindowParams window_params_;
};

}  // namespace airground::control
