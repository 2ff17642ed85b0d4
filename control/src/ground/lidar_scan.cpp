#include "airground/control/ground/lidar_scan.h"

#include <cmath>

namespace airground::control {

Eigen::Vector2d LidarScan::point(std::size_t i) const {
  const double a = angle(i);
  return ranges[i] * Eigen::Vector2d(std::cos(a), std::sin(a));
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
