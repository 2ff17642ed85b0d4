#include "airground/control/ground/lidar_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace airground::control {

Eigen::Vector2d LidarScan::point(std::size_t i) const {
  const double a = angle(i);
  return ranges[i] * Eigen::Vector2d(std::cos(a), std::sin(a));
}

LidarScan scanSeenFrom(const LidarScan& scan, const Eigen::Vector2d& position_then, double heading_then,
                       const Eigen::Vector2d& position_now, double heading_now) {
  LidarScan moved = scan;
  std::fill(moved.ranges.begin(), moved.ranges.end(), std::numeric_limits<double>::infinity());
  const double c0 = std::cos(heading_then), s0 = std::sin(heading_then);
  const double c1 = std::cos(heading_now), s1 = std::sin(heading_now);
  const auto beams = static_cast<long>(moved.size());
  // Within half a beam of 2π: a scan that crossed the wire has float angles (ROS's
  // LaserScan), 360 × float(π/180) falls short of 2π by 10⁻⁷.
  const bool full_circle = static_cast<double>(beams) * moved.angle_increment >= 2.0 * M_PI - 0.5 * moved.angle_increment;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.isValidReturn(i)) continue;
    const Eigen::Vector2d b = scan.point(i);  // in the body frame then
    const Eigen::Vector2d d = position_then + Eigen::Vector2d(c0 * b.x() - s0 * b.y(), s0 * b.x() + c0 * b.y()) - position_now;
    const Eigen::Vector2d q(c1 * d.x() + s1 * d.y(), -s1 * d.x() + c1 * d.y());  // in the body frame now
    const double range = q.norm();
    if (range < moved.range_min || range > moved.range_max) continue;
    long j = std::lround((std::atan2(q.y(), q.x()) - moved.angle_min) / moved.angle_increment);
    if (full_circle) j = ((j % beams) + beams) % beams;
    if (j < 0 || j >= beams) continue;
    double& r = moved.ranges[static_cast<std::size_t>(j)];
    r = std::min(r, range);
  }
  return moved;
}

Status validateScan(const LidarScan& scan) {
  if (scan.ranges.empty()) return makeError("scan.ranges: is empty");
  if (!std::isfinite(scan.angle_min)) return makeError("scan.angle_min: must be finite");
  if (!std::isfinite(scan.angle_increment) || scan.angle_increment <= 0.0)
    return makeError("scan.angle_increment: must be positive and finite");
  if (!std::isfinite(scan.range_min) || !std::isfinite(scan.range_max) || scan.range_min < 0.0 ||
      scan.range_max <= scan.range_min)
    return makeError("scan.range_min/range_max: need 0 <= range_min < range_max, both finite");
  return okStatus();
}

}  // namespace airground::control
