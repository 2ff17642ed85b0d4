#include "airground/mission/ugv_node.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace airground::mission {
namespace {

// Distance along the ray from `origin` in direction `u` (unit) to the nearest crossing of
// the polygon's edges; +∞ when it crosses none.
double rayToPolygon(const Polygon& polygon, const Eigen::Vector2d& origin, const Eigen::Vector2d& u) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i], e = polygon[(i + 1) % polygon.size()] - a;
    const double denominator = u.x() * e.y() - u.y() * e.x();
    if (std::abs(denominator) < 1e-12) continue;  // parallel
    const Eigen::Vector2d w = a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denominator;  // along the ray
    const double s = (w.x() * u.y() - w.y() * u.x()) / denominator;  // along the edge
    if (t > 0.0 && s >= 0.0 && s <= 1.0) nearest = std::min(nearest, t);
  }
  return nearest;
}

}  // namespace

UgvNode::UgvNode(Bus& bus, std::string robot, const control::LocalPlanner& planner, Polygon area, UgvParams params)
    : bus_(bus), robot_(std::move(robot)), planner_(planner), area_(std::move(area)), params_(params) {
  bus_.subscribe<RobotPose>(topics::pose(robot_), [this](const RobotPose& p) {
    pose_ = p;
    if (!recent_poses_.empty() && p.stamp_ns < recent_poses_.back().stamp_ns) recent_poses_.clear();  // a restart
    recent_poses_.push_back(p);
    while (recent_poses_.front().stamp_ns < p.stamp_ns - 1'000'000'000) recent_poses_.pop_front();
  });
  bus_.subscribe<LidarScan>(topics::scan(robot_), [this](const LidarScan& s) {
    control::LidarScan scan;
    scan.angle_min = s.angle_min;
    scan.angle_increment = s.angle_increment;
    scan.range_min = s.range_min;
    scan.range_max = s.range_max;
    scan.ranges.assign(s.ranges.begin(), s.ranges.end());
    scan_ = std::move(scan);
    scan_stamp_ = s.stamp_ns;
  });
  bus_.subscribe<Assignment>(topics::assignment(robot_), [this](const Assignment& a) {
    // Stale: older than the one held. By stamp first, then round: a coordinator restarted
    // numbers its rounds from 1 again, but its assignments are newer.
    if (a.stamp_ns < assignment_.stamp_ns || (a.stamp_ns == assignment_.stamp_ns && a.round < assignment_.round)) return;
    const bool new_round = a.round != assignment_.round;
    const bool new_goal = a.target_id != assignment_.target_id || a.park != assignment_.park ||
                          (a.park && new_round);
    if (new_goal) {  // progress is measured towards one goal
      best_distance_ = std::numeric_limits<double>::infinity();
      best_distance_at_ = a.stamp_ns;
    }
    if ((new_round || a.target_id != assignment_.target_id) && a.target_id != finished_target_) finished_target_ = -1;
    if (new_round) parked_ = false;
    assignment_ = a;
  });
}

std::vector<PeriodicTask> UgvNode::tasks() {
  std::vector<PeriodicTask> tasks = {{robot_ + "/plan", params_.planner_rate, [this](TimeNs now) { plan(now); }}};
  // Only the command of this cycle, and not at the instant it went out: a command older
  // than one period (the node was held, e.g. while the coordinator was lost) is not the
  // planner's any more.
  const TimeNs period = static_cast<TimeNs>(std::llround(1e9 / params_.planner_rate));
  if (params_.command_resend_rate > 0.0)
    tasks.push_back({robot_ + "/resend", params_.command_resend_rate, [this, period](TimeNs now) {
                       if (!last_command_ || now == last_command_->stamp_ns || now - last_command_->stamp_ns >= period)
                         return;
                       VelocityCommand again = *last_command_;
                       again.stamp_ns = now;
                       bus_.publish(topics::velocityCommand(robot_), again);
                     }});
  return tasks;
}

void UgvNode::publishCommand(TimeNs now, double linear, double angular) {
  last_command_ = VelocityCommand{now, robot_, linear, angular};
  bus_.publish(topics::velocityCommand(robot_), *last_command_);
}

void UgvNode::endTask(TimeNs now, TaskOutcome outcome) {
  finished_target_ = assignment_.target_id;
  bus_.publish(topics::reached(), ReachedEvent{now, robot_, assignment_.target_id, outcome, pose_->position});
}

bool UgvNode::madeProgress(TimeNs now, double distance) {
  if (distance < best_distance_ - params_.progress_step) {
    best_distance_ = distance;
    best_distance_at_ = now;
  }
  return toSeconds(now - best_distance_at_) <= params_.give_up_after;
}

void UgvNode::plan(TimeNs now) {
  const bool has_task = assignment_.target_id >= 0 && assignment_.target_id != finished_target_;
  const bool parking = assignment_.target_id < 0 && assignment_.park && !parked_;
  if (!(has_task || parking) || !pose_ || !scan_) {
    publishCommand(now, 0.0, 0.0);
    return;
  }
  const Eigen::Vector2d position(pose_->position.x, pose_->position.y);
  const Eigen::Vector2d goal(assignment_.goal.x, assignment_.goal.y);
  const double distance = (goal - position).norm();
  if (parking) {
    // Out of the others' way: stop at the spot, or where the way to it ends (blocked).
    if (distance <= params_.reach_radius || !madeProgress(now, distance)) {
      parked_ = true;
      publishCommand(now, 0.0, 0.0);
      return;
    }
    return drive(now, position, goal);
  }
  if (distance <= params_.reach_radius) {
    publishCommand(now, 0.0, 0.0);
    endTask(now, TaskOutcome::kReached);
    return;
  }
  if (!madeProgress(now, distance)) {
    publishCommand(now, 0.0, 0.0);
    endTask(now, TaskOutcome::kGaveUp);
    return;
  }
  drive(now, position, goal);
}

void UgvNode::drive(TimeNs now, const Eigen::Vector2d& position, const Eigen::Vector2d& goal) {
  control::PlannerInput input;
  input.pose.position = position;
  input.pose.heading = yawOf(pose_->orientation);
  // The base's current (v, ω), from motion capture: speed along the heading, yaw rate.
  input.velocity.linear = pose_->linear_velocity.x * std::cos(input.pose.heading) +
                          pose_->linear_velocity.y * std::sin(input.pose.heading);
  input.velocity.angular = pose_->angular_velocity.z;
  input.goal = goal;
  // The scan as seen from the pose the planner starts from: taken at its stamp, from the
  // pose then, it is an older view when scans are lost or late (a lossy link), and a robot
  // turning at 1.6 rad/s sees its obstacles 0.3 rad off after 0.2 s. Each return is moved
  // into the current frame (as nav2's costmap places a scan through the transform at its
  // stamp) and binned again by its new bearing, the nearest return per beam.
  control::LidarScan moved;
  input.scan = &*scan_;
  const auto then = std::find_if(recent_poses_.rbegin(), recent_poses_.rend(),
                                 [&](const RobotPose& p) { return p.stamp_ns <= scan_stamp_; });
  if (then != recent_poses_.rend() && then->stamp_ns != pose_->stamp_ns) {
    moved = control::scanSeenFrom(*scan_, Eigen::Vector2d(then->position.x, then->position.y), yawOf(then->orientation),
                                  position, input.pose.heading);
    // What moved since: another robot may have come closer by its speed times the age.
    const double closer = params_.moving_obstacle_speed * toSeconds(pose_->stamp_ns - scan_stamp_);
    if (closer > 0.0)
      for (std::size_t i = 0; i < moved.size(); ++i)
        if (moved.isValidReturn(i)) moved.ranges[i] = std::max(moved.range_min, moved.ranges[i] - closer);
    input.scan = &moved;
  }
  control::LidarScan walled;
  if (params_.border_is_wall && area_.size() >= 3) {
    walled = *input.scan;
    for (std::size_t i = 0; i < walled.size(); ++i) {
      const double angle = input.pose.heading + walled.angle(i);
      const double wall = rayToPolygon(area_, position, Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      if (wall >= walled.range_min && wall <= walled.range_max && !(walled.isValidReturn(i) && walled.ranges[i] <= wall))
        walled.ranges[i] = wall;
    }
    input.scan = &walled;
  }
  const control::PlanResult result = planner_.computeVelocity(input);
  last_status_ = result.status;
  publishCommand(now, result.command.linear, result.command.angular);
}

}  // namespace airground::mission
