#pragma once
// A ground robot's node (one per UGV, on board the robot in the paper): drives to the
// target of its latest assignment with a local planner (GD-DWA or DWA) on its own LiDAR
// scan and motion-capture pose, never a map, and reports when the target is reached
// (within the reach radius) or given up (no progress for a while). Told to park, it drives
// to the parking spot and stops there (or where its way there is blocked). The border of
// the search area counts as a wall.
//
// Subscribes: <ugv>/odom, <ugv>/scan, <ugv>/assignment (an assignment older than the one
//             held — by stamp, then round — is ignored).
// Publishes:  <ugv>/cmd_vel (every planning cycle, and again at command_resend_rate),
//             targets/reached.

#include <deque>
#include <optional>
#include <string>

#include "airground/control/planners/local_planner.h"
#include "airground/mission/bus.h"
#include "airground/mission/node.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct UgvParams {
  double planner_rate = 10.0;  ///< Hz; matches the planner's control_period
  double reach_radius = 0.15;  ///< m: the target counts as reached inside it
  /// The target is given up when the distance to it has not shrunk by progress_step
  /// within give_up_after seconds (blocked, or circling a trap); parking ends the same way.
  double give_up_after = 60.0;
  double progress_step = 0.05;  ///< m
  /// The search area's border is a wall for the planner: the beams that cross it end there,
  /// so a robot rounding an obstacle or another robot never drives out of the area.
  bool border_is_wall = true;
  /// The fastest an obstacle in a scan may move (m/s): another robot. A scan older than
  /// the pose the planner starts from has each return brought this much closer per second
  /// of its age, so a robot crossing this one keeps its distance on a lossy link.
  double moving_obstacle_speed = 0.22;
  /// Hz; 0: off. Over a lossy link the newest command is sent again at this rate between
  /// planning cycles, as a command stream over radio is, so that a lost command is
  /// replaced before the next cycle instead of leaving the base on the one before.
  double command_resend_rate = 0.0;
};

class UgvNode final : public Node {
public:
  /// `planner` must outlive the node; `area` is the search area (empty: unbounded).
  UgvNode(Bus& bus, std::string robot, const control::LocalPlanner& planner, Polygon area = {}, UgvParams params = {});

  std::string name() const override { return robot_; }
  std::vector<PeriodicTask> tasks() override;

  /// What the planner said in the last cycle (for logs and tests).
  control::PlanStatus lastStatus() const { return last_status_; }

private:
  void plan(TimeNs now);
  void drive(TimeNs now, const Eigen::Vector2d& position, const Eigen::Vector2d& goal);
  /// Updates the best distance to the goal; false once it has not shrunk by progress_step
  /// within give_up_after.
  bool madeProgress(TimeNs now, double distance);
  void publishCommand(TimeNs now, double linear, double angular);
  void endTask(TimeNs now, TaskOutcome outcome);

  Bus& bus_;
  std::string robot_;
  const control::LocalPlanner& planner_;
  Polygon area_;
  UgvParams params_;

  std::optional<RobotPose> pose_;
  /// The poses of the last second, oldest first: the pose each scan was taken from.
  std::deque<RobotPose> recent_poses_;
  std::optional<control::LidarScan> scan_;
  TimeNs scan_stamp_ = 0;
  Assignment assignment_;
  std::int32_t finished_target_ = -1;  ///< the task already reported (until a new round)
  bool parked_ = false;                ///< the parking of this round is over
  double best_distance_ = 0.0;
  TimeNs best_distance_at_ = 0;
  control::PlanStatus last_status_ = control::PlanStatus::kInvalidInput;
  std::optional<VelocityCommand> last_command_;  ///< what the resend task sends again
};

}  // namespace airground::mission
