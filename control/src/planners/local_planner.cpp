#include "airground/control/planners/local_planner.h"

#include <Eigen/Geometry>

#include <cmath>

namespace airground::control {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kMoving: return "moving";
    case PlanStatus::kGoalReached: return "goal_reached";
    case PlanStatus::kNoAdmissible: return "no_admissible_velocity";
    case PlanStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

PlanResult LocalPlanner::computeVelocity(const PlannerInput& in) const {
  PlanResult out;  // (0, 0): the safe output of every non-moving status
  auto invalid = [&out](std::string reason) {
    out.status = PlanStatus::kInvalidInput;
    out.reason = std::move(reason);
    return out;
  };
  if (!in.pose.position.allFinite() || !std::isfinite(in.pose.heading)) return invalid("pose: must be finite");
  if (!std::isfinite(in.velocity.linear) || !std::isfinite(in.velocity.angular))
    return invalid("velocity: must be finite");
  if (!in.goal.allFinite()) return invalid("goal: must be finite");
  if (in.scan == nullptr) return invalid("scan: missing");
  if (Status s = validateScan(*in.scan); !s) return invalid(s.error().message);

  const Eigen::Vector2d goal_in_body = Eigen::Rotation2Dd(-in.pose.heading) * (in.goal - in.pose.position);
  if (goal_in_body.norm() <= window_params_.goal_tolerance) {
    out.status = PlanStatus::kGoalReached;
    return out;
  }
  const DynamicWindow window(window_params_, in.velocity, *in.scan);
  const Search found = search(window, goal_in_body);
  out.cost_evaluations = found.evaluations;
  if (!found.found || !std::isfinite(found.command.linear) || !std::isfinite(found.command.angular)) {
    out.status = PlanStatus::kNoAdmissible;
    return out;
  }
  out.status = PlanStatus::kMoving;
  out.command = found.command;
  return out;
}

}  // namespace airground::control
