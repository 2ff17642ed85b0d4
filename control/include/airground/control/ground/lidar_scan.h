#pragma once
// A planar LiDAR scan in the sensor's body frame B (x forward, y left), as in ROS's
// sensor_msgs/LaserScan: beam i points at angle_min + i·angle_increment, counter-clockwise
// from x. Defaults: the TurtleBot3's LDS-01, 360 beams of 1°, 0.12–3.5 m.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

#include "airground/core/result.h"

namespace airground::control {

struct LidarScan {
  double angle_min = 0.0;                  ///< angle of beam 0 [rad]
  double angle_increment = 2.0 * M_PI / 360.0;  ///< [rad], positive
  double range_min = 0.12;                 ///< nearest valid return [m]
  double range_max = 3.5;                  ///< farthest valid return [m]
  /// One range per beam [m]. +∞ means no return within range_max (REP 117); a value
  /// outside [range_min, range_max] or NaN is not a valid return and is ignored.
  std::vector<double> ranges;

  std::size_t size() const { return ranges.size(); }
  double angle(std::size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
  bool isValidReturn(std::size_t i) const {
    return ranges[i] >= range_min && ranges[i] <= range_max;  // false for NaN and ∞
  }
  /// The return of beam i as a point in B [m] (meaningful when isValidReturn(i)).
  Eigen::Vector2d point(std::size_t i) const;
};

/// The scan taken from the planar pose (position_then, heading_then) in I as seen from
/// (position_now, heading_now): every valid return moved into the new body frame and
/// binned again by its new bearing, the nearest per beam; beams that get none are +∞ (no
/// return). A full-circle scan wraps around. The same angles, range limits and size.
LidarScan scanSeenFrom(const LidarScan& scan, const Eigen::Vector2d& position_then, double heading_then,
                       const Eigen::Vector2d& position_now, double heading_now);

/// Checks a scan before use: at least one beam, a positive finite angle increment, and
/// 0 ≤ range_min < range_max, all finite. Fails with a one-line message naming the field.
Status validateScan(const LidarScan& scan);

}  // namespace airground::control
