#pragma once
// The core DWA and GD-DWA share (Fox, Burgard & Thrun 1997): the dynamic window of
// velocities reachable within one control period, the prediction of the circular arc a
// (v, ω) pair drives, the free length along that arc before the robot's disc touches a scan
// return, and the admissibility test "can stop before the obstacle".
//
// All quantities are in the robot's body frame B at the time of the scan (x forward,
// y left), SI units. A planner builds one DynamicWindow per control cycle.

#include <Eigen/Core>

#include <vector>

#include "airground/control/ground/lidar_scan.h"
#include "airground/control/ground/unicycle_model.h"
#include "airground/core/result.h"

namespace airground::control {

/// Window, prediction and safety parameters, shared by every planner. Defaults: a
/// TurtleBot3 Burger (limits as in UnicycleParams, disc of radius 0.105 m) at 10 Hz.
struct DynamicWindowParams {
  double min_linear_speed = 0.0;          ///< lowest v the planner commands [m/s] (0: no reversing; the LiDAR-only planners cannot check behind well)
  double max_linear_speed = 0.22;         ///< [m/s]
  double max_angular_speed = 2.84;        ///< |ω| bound [rad/s]
  double max_linear_acceleration = 2.5;   ///< [m/s²], also the braking deceleration
  double max_angular_acceleration = 3.2;  ///< [rad/s²]
  double control_period = 0.1;            ///< planner cycle [s]; the window is ± acceleration × period
  /// The longest the base may go on applying one command [s], when the next ones can be
  /// lost (a lossy link): its command time-out, after which it stops (diff_drive_controller's
  /// cmd_vel_timeout). The admissibility test brakes after max(control_period, command_hold).
  /// 0: one control period, for a link that loses nothing (the in-process twin).
  double command_hold = 0.0;
  double horizon = 1.5;                   ///< prediction time of the objectives [s]
  int linear_samples = 11;                ///< window discretisation along v (DWA's grid; GD-DWA's step unit)
  int angular_samples = 21;               ///< window discretisation along ω
  double robot_radius = 0.105;            ///< disc enclosing the robot [m]
  double safety_margin = 0.03;            ///< added to robot_radius in every clearance test [m]
  double clearance_cap = 1.0;             ///< free arc lengths are computed up to this [m]
  double goal_tolerance = 0.1;            ///< distance at which the goal counts as reached [m]
};

/// Fails naming the field when a value is out of range (speeds and accelerations positive,
/// min_linear_speed in [−max, max), at least 2 samples per axis, …).
Status validate(const DynamicWindowParams& params);

/// The rectangle of reachable velocities.
struct VelocityWindow {
  double v_min = 0.0, v_max = 0.0;  ///< [m/s]
  double w_min = 0.0, w_max = 0.0;  ///< [rad/s]
};

class DynamicWindow {
public:
  /// The window around the current velocity (clipped to the speed limits) and the valid
  /// returns of scan within reach (clearance_cap + inflated radius), as points in B.
  /// params must have passed validate() and scan validateScan().
  DynamicWindow(const DynamicWindowParams& params, const VelocityCommand& current, const LidarScan& scan);

  const DynamicWindowParams& params() const { return params_; }
  const VelocityWindow& window() const { return window_; }
  const std::vector<Eigen::Vector2d>& obstacles() const { return obstacles_; }
  double inflatedRadius() const { return params_.robot_radius + params_.safety_margin; }

  /// Grid sample i of linear_samples (i = 0 at v_min) and j of angular_samples.
  double linearSample(int i) const;
  double angularSample(int j) const;
  /// Spacing of the grid along each axis [m/s], [rad/s] (0 for a degenerate window).
  double linearStep() const;
  double angularStep() const;

  /// Pose after driving (v, ω) for the horizon, from the origin of B (eq. 4, exact).
  Pose2D predict(double v, double omega) const;

  /// Arc length [m] the inflated disc can drive along the arc of (v, ω) before touching
  /// a scan return, capped at clearance_cap (0 if it already touches one). For v = 0 the
  /// disc turns in place and sweeps nothing new: the cap, unless it already touches.
  double freeLength(double v, double omega) const;

  /// Admissible (Fox et al.): after one more control period at v the robot can still brake
  /// at max_linear_acceleration within free_length: v·T + v²/(2a) ≤ free_length, with T the
  /// longest the command may stay applied, max(control_period, command_hold).
  bool isAdmissible(double v, double free_length) const;

private:
  DynamicWindowParams params_;
  VelocityWindow window_;
  std::vector<Eigen::Vector2d> obstacles_;
};

}  // namespace airground::control
