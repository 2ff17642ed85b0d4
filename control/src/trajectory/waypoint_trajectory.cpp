#include "airground/control/trajectory/waypoint_trajectory.h"

#include <algorithm>

#include "../validation.h"

namespace airground::control {

Result<WaypointTrajectory> WaypointTrajectory::create(const std::vector<Eigen::Vector3d>& waypoints,
                                                      const TrajectoryLimits& limits) {
  if (waypoints.empty()) return makeError("waypoints: at least one waypoint is needed");
  for (std::size_t i = 0; i < waypoints.size(); ++i)
    if (!waypoints[i].allFinite())
      return makeError("waypoints[" + std::to_string(i) + "]: must be finite");
  for (Status s : {detail::requirePositive("limits.max_speed", limits.max_speed),
                   detail::requirePositive("limits.max_acceleration", limits.max_acceleration)})
    if (!s) return s.error();

  WaypointTrajectory t;
  t.waypoints_ = waypoints;
  t.start_times_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    auto profile = TrapezoidalProfile::create((waypoints[i + 1] - waypoints[i]).norm(),
                                              limits.max_speed, limits.max_acceleration);
    if (!profile) return profile.error();
    t.start_times_.push_back(t.start_times_.back() + profile->duration());
    t.segments_.push_back(*profile);
  }
  return t;
}

double WaypointTrajectory::duration() const { return start_times_.back(); }

TrajectorySample WaypointTrajectory::sample(double t) const {
  TrajectorySample out;
  if (segments_.empty() || t <= 0.0) {
    out.position = waypoints_.front();
    return out;
  }
  if (t >= duration()) {
    out.position = waypoints_.back();
    return out;
  }
  // The segment under way: the last one that started at or before t.
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), t);
  const std::size_t i = std::min<std::size_t>(std::distance(start_times_.begin(), it) - 1,
                                               segments_.size() - 1);
  const Eigen::Vector3d delta = waypoints_[i + 1] - waypoints_[i];
  const double length = delta.norm();
  const Eigen::Vector3d dir = length > 0.0 ? Eigen::Vector3d(delta / length) : Eigen::Vector3d::Zero();
  const ProfileSample s = segments_[i].sample(t - start_times_[i]);
  out.position = waypoints_[i] + s.distance * dir;
  out.velocity = s.speed * dir;
  out.acceleration = s.acceleration * dir;
  return out;
}

}  // namespace airground::control
