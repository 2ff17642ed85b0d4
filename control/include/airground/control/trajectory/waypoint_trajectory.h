#pragma once
// The desired trajectory ξ_qd(t), ξ̇_qd(t) of the paper's section III.A.2: straight
// segments between consecutive waypoints, each with a rest-to-rest trapezoidal profile
// whose speed is bounded by ε (|ξ̇_qd| ≤ ε), handed to the controller of eq. 5.

#include <Eigen/Core>

#include <vector>

#include "airground/control/trajectory/trapezoidal_profile.h"
#include "airground/core/result.h"

namespace airground::control {

struct TrajectoryLimits {
  double max_speed = 0.2;         ///< ε [m/s], bound on |ξ̇_qd|
  double max_acceleration = 0.2;  ///< bound on |ξ̈_qd| [m/s²]
};

/// Desired position, velocity and acceleration at one time, in I.
struct TrajectorySample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< ξ_qd [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< ξ̇_qd [m/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< ξ̈_qd [m/s²]
};

class WaypointTrajectory {
public:
  /// At least one waypoint, all finite; limits positive. Repeated waypoints are kept as
  /// zero-length segments. Fails naming the waypoint index or the limit.
  static Result<WaypointTrajectory> create(const std::vector<Eigen::Vector3d>& waypoints,
                                           const TrajectoryLimits& limits = {});

  double duration() const;
  const std::vector<Eigen::Vector3d>& waypoints() const { return waypoints_; }
  /// Time [s] at which waypoint i is reached (0 for the first).
  double arrivalTime(std::size_t i) const { return start_times_[i]; }
  /// Sample at time t [s], clamped to [0, duration()]: the first waypoint before the
  /// start, the last one at rest after the end.
  TrajectorySample sample(double t) const;

private:
  WaypointTrajectory() = default;
  std::vector<Eigen::Vector3d> waypoints_;
  std::vector<TrapezoidalProfile> segments_;
  std::vector<double> start_times_;  // one per waypoint
};

}  // namespace airground::control
