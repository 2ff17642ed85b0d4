#pragma once
// The obstacles a simulated LiDAR sees: circles, boxes and simple polygons in I. Used by
// the scan simulator and by the planner benchmark to measure clearance; the planners
// themselves never see it (they get scans only).

#include <Eigen/Core>

#include <vector>

namespace airground::control {

struct CircleObstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< [m]
  double radius = 0.1;                               ///< [m]
};

struct BoxObstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d half_size{0.1, 0.1};               ///< half side lengths along the box's axes [m]
  double yaw = 0.0;                                  ///< rotation of the box's x axis from I's x [rad]

  /// The four corners, counter-clockwise.
  std::vector<Eigen::Vector2d> corners() const;
};

struct PolygonObstacle {
  std::vector<Eigen::Vector2d> vertices;  ///< simple polygon, either winding, not closed [m]
};

struct ObstacleField {
  std::vector<CircleObstacle> circles;
  std::vector<BoxObstacle> boxes;
  std::vector<PolygonObstacle> polygons;

  bool empty() const { return circles.empty() && boxes.empty() && polygons.empty(); }

  /// Distance [m] from point to the nearest obstacle surface; negative inside an obstacle;
  /// +∞ for an empty field.
  double signedDistance(const Eigen::Vector2d& point) const;

  /// Range [m] along the unit direction from origin to the first obstacle surface, or +∞
  /// when nothing is hit within max_range.
  double raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double max_range) const;
};

}  // namespace airground::control
