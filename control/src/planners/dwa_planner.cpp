#include "airground/control/planners/dwa_planner.h"

#include <cmath>
#include <limits>

#include "../validation.h"

namespace airground::control {

Result<DwaPlanner> DwaPlanner::create(const DynamicWindowParams& window, const DwaParams& p) {
  for (Status s : {validate(window), detail::requireNonNegative("dwa.heading_weight", p.heading_weight),
                   detail::requireNonNegative("dwa.distance_weight", p.distance_weight),
                   detail::requireNonNegative("dwa.velocity_weight", p.velocity_weight)})
    if (!s) return s.error();
  return DwaPlanner(window, p);
}

LocalPlanner::Search DwaPlanner::search(const DynamicWindow& window, const Eigen::Vector2d& goal) const {
  const DynamicWindowParams& wp = window.params();
  Search best;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < wp.linear_samples; ++i) {
    const double v = window.linearSample(i);
    for (int j = 0; j < wp.angular_samples; ++j) {
      const double omega = window.angularSample(j);
      ++best.evaluations;
      const double free = window.freeLength(v, omega);
      if (!window.isAdmissible(v, free)) continue;
      // Eq. 9, each term normalised to [0, 1].
      const Pose2D end = window.predict(v, omega);
      const Eigen::Vector2d to_goal = goal - end.position;
      const double bearing = wrapAngle(std::atan2(to_goal.y(), to_goal.x()) - end.heading);
      const double heading = 1.0 - std::abs(bearing) / M_PI;
      const double dist = free / wp.clearance_cap;
      const double velocity = v / wp.max_linear_speed;
      const double score = params_.heading_weight * heading + params_.distance_weight * dist +
                           params_.velocity_weight * velocity;
      if (score > best_score) {
        best_score = score;
        best.found = true;
        best.command = {v, omega};
      }
    }
  }
  return best;
}

}  // namespace airground::control
