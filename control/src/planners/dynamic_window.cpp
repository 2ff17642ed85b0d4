#include "airground/control/planners/dynamic_window.h"

#include <algorithm>
#include <cmath>

#include "../validation.h"

namespace airground::control {

Status validate(const DynamicWindowParams& p) {
  for (Status s : {detail::requirePositive("window.max_linear_speed", p.max_linear_speed),
                   detail::requirePositive("window.max_angular_speed", p.max_angular_speed),
                   detail::requirePositive("window.max_linear_acceleration", p.max_linear_acceleration),
                   detail::requirePositive("window.max_angular_acceleration", p.max_angular_acceleration),
                   detail::requirePositive("window.control_period", p.control_period),
                   detail::requirePositive("window.horizon", p.horizon),
                   detail::requirePositive("window.robot_radius", p.robot_radius),
                   detail::requireNonNegative("window.safety_margin", p.safety_margin),
                   detail::requireNonNegative("window.command_hold", p.command_hold),
                   detail::requirePositive("window.clearance_cap", p.clearance_cap),
                   detail::requirePositive("window.goal_tolerance", p.goal_tolerance),
                   detail::requireFinite("window.min_linear_speed", p.min_linear_speed)})
    if (!s) return s;
  if (p.min_linear_speed < -p.max_linear_speed || p.min_linear_speed >= p.max_linear_speed)
    return makeError("window.min_linear_speed: must lie in [-max_linear_speed, max_linear_speed)");
  if (p.linear_samples < 2) return makeError("window.linear_samples: must be at least 2");
  if (p.angular_samples < 2) return makeError("window.angular_samples: must be at least 2");
  return okStatus();
}

DynamicWindow::DynamicWindow(const DynamicWindowParams& p, const VelocityCommand& current, const LidarScan& scan)
    : params_(p) {
  // Velocities reachable within one period, intersected with the speed limits. A current
  // velocity outside the limits still yields a non-empty window at the nearest limit.
  auto range = [](double now, double reach, double lo, double hi) {
    return std::pair<double, double>{std::clamp(now - reach, lo, hi), std::clamp(now + reach, lo, hi)};
  };
  std::tie(window_.v_min, window_.v_max) = range(current.linear, p.max_linear_acceleration * p.control_period,
                                                 p.min_linear_speed, p.max_linear_speed);
  std::tie(window_.w_min, window_.w_max) = range(current.angular, p.max_angular_acceleration * p.control_period,
                                                 -p.max_angular_speed, p.max_angular_speed);
  const double reach = p.clearance_cap + inflatedRadius();
  obstacles_.reserve(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (scan.isValidReturn(i) && scan.ranges[i] <= reach) obstacles_.push_back(scan.point(i));
}

double DynamicWindow::linearStep() const {
  return (window_.v_max - window_.v_min) / (params_.linear_samples - 1);
}
double DynamicWindow::angularStep() const {
  return (window_.w_max - window_.w_min) / (params_.angular_samples - 1);
}
double DynamicWindow::linearSample(int i) const { return window_.v_min + i * linearStep(); }
double DynamicWindow::angularSample(int j) const { return window_.w_min + j * angularStep(); }

Pose2D DynamicWindow::predict(double v, double omega) const {
  return integrateArc(Pose2D{}, v, omega, params_.horizon);
}

double DynamicWindow::freeLength(double v, double omega) const {
  const double r_inflated = inflatedRadius();
  const double r_robot2 = params_.robot_radius * params_.robot_radius;
  const double cap = params_.clearance_cap;
  // A return already inside the inflated disc (but outside the robot) only forbids getting
  // closer to it: its contact radius shrinks to its current distance. Without this, a robot
  // that grazed its margin could never move again.
  auto contactRadius = [&](const Eigen::Vector2d& p) {
    return std::min(r_inflated, std::sqrt(p.squaredNorm()) - 1e-6);
  };
  double free = cap;
  for (const Eigen::Vector2d& p : obstacles_)
    if (p.squaredNorm() <= r_robot2) return 0.0;  // touching the robot itself
  if (std::abs(v) < 1e-9) return cap;               // turning in place sweeps nothing new
  const double sign_v = v > 0.0 ? 1.0 : -1.0;
  const double curvature = omega / v;
  const double r_max2 = r_inflated * r_inflated;
  if (std::abs(curvature) < 1e-6) {
    // Straight line along ±x.
    for (const Eigen::Vector2d& p : obstacles_) {
      const double ahead = sign_v * p.x();
      const double lateral2 = p.y() * p.y();
      if (lateral2 >= r_max2) continue;
      const double r = p.squaredNorm() < r_max2 ? contactRadius(p) : r_inflated;
      if (lateral2 >= r * r) continue;
      const double half = std::sqrt(r * r - lateral2);
      if (ahead - half <= 0.0) continue;  // behind, or beside and moving away
      free = std::min(free, ahead - half);
    }
    return free;
  }
  // Arc of radius R = 1/|κ| about c = (0, R), mirrored so that it turns left and, for
  // reversing, mirrored in x so that it drives forward. The disc centre is at angle θ ≥ 0
  // along the arc: c + R·(sin θ, −cos θ). It touches p when R² + d² − 2·R·d·cos(θ − θ_p) =
  // r², with d = |p − c| and θ_p the angle of p along the arc.
  const double R = 1.0 / std::abs(curvature);
  const double mirror_y = curvature > 0.0 ? 1.0 : -1.0;  // after the x mirror the arc turns to sign(κ)
  const double inner2 = R > r_inflated ? (R - r_inflated) * (R - r_inflated) : 0.0;
  const double outer2 = (R + r_inflated) * (R + r_inflated);
  for (const Eigen::Vector2d& point : obstacles_) {
    const Eigen::Vector2d p(sign_v * point.x(), mirror_y * point.y());
    const Eigen::Vector2d q(p.x(), p.y() - R);  // relative to the centre
    const double d2 = q.squaredNorm();
    if (d2 <= inner2 || d2 >= outer2) continue;  // the annulus the disc sweeps misses p
    const double r = p.squaredNorm() < r_max2 ? contactRadius(p) : r_inflated;
    const double d = std::sqrt(d2);
    if (std::abs(d - R) >= r) continue;
    double theta_p = std::atan2(q.y(), q.x()) + M_PI / 2;  // angle of p along the arc
    if (theta_p < 0.0) theta_p += 2.0 * M_PI;
    const double half = std::acos(std::clamp((R * R + d2 - r * r) / (2.0 * R * d), -1.0, 1.0));
    double first = theta_p - half;  // the start pose is outside the contact interval
    if (first <= 0.0) first += 2.0 * M_PI;  // only for shrunk radii: p is being left behind
    free = std::min(free, R * first);
  }
  return free;
}

bool DynamicWindow::isAdmissible(double v, double free_length) const {
  const double s = std::abs(v);
  const double held = std::max(params_.control_period, params_.command_hold);
  return s * held + s * s / (2.0 * params_.max_linear_acceleration) <= free_length;
}

}  // namespace airground::control
