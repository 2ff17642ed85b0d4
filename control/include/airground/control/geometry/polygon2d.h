#pragma once
// Planar primitives shared by coverage planning, the obstacle field and the scan simulator.

#include <Eigen/Core>

#include <vector>

namespace airground::control {

/// Even–odd point-in-polygon test (a point exactly on an edge may go either way).
bool pointInPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point);

/// Distance [m] from point to the segment [a, b].
double distanceToSegment(const Eigen::Vector2d& point, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Range t ≥ 0 at which the ray origin + t·direction meets segment [a, b], or +∞.
double raySegmentRange(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                       const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Range t ≥ 0 at which the ray origin + t·direction (unit) first meets the circle, or +∞.
/// A ray starting inside the circle meets it where it leaves.
double rayCircleRange(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                      const Eigen::Vector2d& centre, double radius);

}  // namespace airground::control
