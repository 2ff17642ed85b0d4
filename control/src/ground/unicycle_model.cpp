#include "airground/control/ground/unicycle_model.h"

#include <algorithm>
#include <cmath>

#include "../validation.h"

namespace airground::control {
namespace {

double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

}  // namespace

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [−π, π]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

Pose2D integrateArc(const Pose2D& start, double v, double omega, double t) {
  const double psi = start.heading;
  const double dpsi = omega * t;
  Pose2D out;
  if (std::abs(dpsi) < 1e-9) {
    // Straight line (the arc's limit); second-order term keeps it smooth in ω.
    const double mid = psi + 0.5 * dpsi;
    out.position = start.position + v * t * Eigen::Vector2d(std::cos(mid), std::sin(mid));
  } else {
    // Eq. 4 integrated at constant (v, ω): a circle of radius v/ω.
    const double r = v / omega;
    out.position = start.position + r * Eigen::Vector2d(std::sin(psi + dpsi) - std::sin(psi),
                                                        std::cos(psi) - std::cos(psi + dpsi));
  }
  out.heading = wrapAngle(psi + dpsi);
  return out;
}

Result<UnicycleModel> UnicycleModel::create(const UnicycleParams& p) {
  for (Status s : {detail::requirePositive("unicycle.max_linear_speed", p.max_linear_speed),
                   detail::requirePositive("unicycle.max_angular_speed", p.max_angular_speed),
                   detail::requirePositive("unicycle.max_linear_acceleration", p.max_linear_acceleration),
                   detail::requirePositive("unicycle.max_angular_acceleration", p.max_angular_acceleration)})
    if (!s) return s.error();
  return UnicycleModel(p);
}

Result<UnicycleState> UnicycleModel::step(const UnicycleState& state, const VelocityCommand& command,
                                          double dt) const {
  if (Status s = detail::requirePositive("dt", dt); !s) return s.error();
  if (!state.pose.position.allFinite() || !std::isfinite(state.pose.heading) ||
      !std::isfinite(state.velocity.linear) || !std::isfinite(state.velocity.angular))
    return makeError("state: pose and velocity must be finite");
  const bool finite_command = std::isfinite(command.linear) && std::isfinite(command.angular);
  const VelocityCommand target = finite_command ? command : VelocityCommand{};

  const UnicycleParams& p = params_;
  UnicycleState next;
  next.velocity.linear = std::clamp(approach(state.velocity.linear, target.linear, p.max_linear_acceleration * dt),
                                    -p.max_linear_speed, p.max_linear_speed);
  next.velocity.angular = std::clamp(approach(state.velocity.angular, target.angular, p.max_angular_acceleration * dt),
                                     -p.max_angular_speed, p.max_angular_speed);
  // The velocities ramp linearly over the step; their mean makes the arc second-order exact.
  next.pose = integrateArc(state.pose, 0.5 * (state.velocity.linear + next.velocity.linear),
                           0.5 * (state.velocity.angular + next.velocity.angular), dt);
  return next;
}

}  // namespace airground::control
