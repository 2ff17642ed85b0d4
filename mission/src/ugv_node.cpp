#include "airground/mission/ugv_node.h"

#include <cmath>
#include <limits>

namespace airground::mission {

UgvNode::UgvNode(Bus& bus, std::string robot, const control::LocalPlanner& planner, UgvParams params)
    : bus_(bus), robot_(std::move(robot)), planner_(planner), params_(params) {
  bus_.subscribe<RobotPose>(topics::pose(robot_), [this](const RobotPose& p) { pose_ = p; });
  bus_.subscribe<LidarScan>(topics::scan(robot_), [this](const LidarScan& s) {
    control::LidarScan scan;
    scan.angle_min = s.angle_min;
    scan.angle_increment = s.angle_increment;
    scan.range_min = s.range_min;
    scan.range_max = s.range_max;
    scan.ranges.assign(s.ranges.begin(), s.ranges.end());
    scan_ = std::move(scan);
  });
  bus_.subscribe<Assignment>(topics::assignment(robot_), [this](const Assignment& a) {
    if (a.round < assignment_.round) return;  // stale
    const bool new_task = a.target_id != assignment_.target_id || a.round != assignment_.round;
    if (a.target_id != assignment_.target_id) {
      best_distance_ = std::numeric_limits<double>::infinity();
      best_distance_at_ = a.stamp_ns;
    }
    if (new_task && a.target_id != finished_target_) finished_target_ = -1;
    assignment_ = a;
  });
}

std::vector<PeriodicTask> UgvNode::tasks() {
  return {{robot_ + "/plan", params_.planner_rate, [this](TimeNs now) { plan(now); }}};
}

void UgvNode::publishCommand(TimeNs now, double linear, double angular) {
  bus_.publish(topics::velocityCommand(robot_), VelocityCommand{now, robot_, linear, angular});
}

void UgvNode::endTask(TimeNs now, TaskOutcome outcome) {
  finished_target_ = assignment_.target_id;
  bus_.publish(topics::reached(), ReachedEvent{now, robot_, assignment_.target_id, outcome, pose_->position});
}

void UgvNode::plan(TimeNs now) {
  const bool has_task = assignment_.target_id >= 0 && assignment_.target_id != finished_target_;
  if (!has_task || !pose_ || !scan_) {
    publishCommand(now, 0.0, 0.0);
    return;
  }
  const Eigen::Vector2d position(pose_->position.x, pose_->position.y);
  const Eigen::Vector2d goal(assignment_.goal.x, assignment_.goal.y);
  const double distance = (goal - position).norm();
  if (distance <= params_.reach_radius) {
    publishCommand(now, 0.0, 0.0);
    endTask(now, TaskOutcome::kReached);
    return;
  }
  if (distance < best_distance_ - params_.progress_step) {
    best_distance_ = distance;
    best_distance_at_ = now;
  } else if (toSeconds(now - best_distance_at_) > params_.give_up_after) {
    publishCommand(now, 0.0, 0.0);
    endTask(now, TaskOutcome::kGaveUp);
    return;
  }

  control::PlannerInput input;
  input.pose.position = position;
  input.pose.heading = yawOf(pose_->orientation);
  // The base's current (v, ω), from motion capture: speed along the heading, yaw rate.
  input.velocity.linear = pose_->linear_velocity.x * std::cos(input.pose.heading) +
                          pose_->linear_velocity.y * std::sin(input.pose.heading);
  input.velocity.angular = pose_->angular_velocity.z;
  input.goal = goal;
  input.scan = &*scan_;
  const control::PlanResult result = planner_.computeVelocity(input);
  last_status_ = result.status;
  publishCommand(now, result.command.linear, result.command.angular);
}

}  // namespace airground::mission
