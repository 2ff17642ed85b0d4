#include "airground/control/quadrotor/quadrotor_controller.h"

#include <algorithm>
#include <cmath>

#include "../validation.h"
#include "airground/control/quadrotor/quaternion_log.h"
#include "airground/control/quadrotor/saturation.h"

namespace airground::control {
namespace {

// Keeps F_u within max_tilt of e_z by shortening its horizontal part; the vertical part is
// kept at least a tenth of the hover thrust so that the direction stays defined.
Eigen::Vector3d limitTilt(Eigen::Vector3d f, double max_tilt, double min_vertical) {
  f.z() = std::max(f.z(), min_vertical);
  const double horizontal = f.head<2>().norm();
  const double bound = f.z() * std::tan(max_tilt);
  if (horizontal > bound) f.head<2>() *= bound / horizontal;
  return f;
}

// q_d whose z_B is along F_u and whose x_B points at the desired yaw.
Eigen::Quaterniond attitudeFromThrustAndYaw(const Eigen::Vector3d& force, double yaw) {
  const Eigen::Vector3d z_b = force.normalized();
  const Eigen::Vector3d x_c(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d y_b = z_b.cross(x_c).normalized();  // tilt ≤ max_tilt < π/2: defined
  const Eigen::Vector3d x_b = y_b.cross(z_b);
  Eigen::Matrix3d R;
  R << x_b, y_b, z_b;
  return Eigen::Quaterniond(R).normalized();
}

}  // namespace

Result<QuadrotorController> QuadrotorController::create(const QuadrotorControllerParams& p,
                                                        const QuadrotorParams& vehicle) {
  for (Status s : {detail::requirePositive("controller.kp_translation", p.kp_translation),
                   detail::requirePositive("controller.kd_translation", p.kd_translation),
                   detail::requirePositive("controller.beta_p", p.beta_p),
                   detail::requirePositive("controller.beta_d", p.beta_d),
                   detail::requirePositive("controller.kp_attitude", p.kp_attitude),
                   detail::requirePositive("controller.kd_attitude", p.kd_attitude),
                   detail::requireNonNegative("controller.min_thrust", p.min_thrust),
                   detail::requirePositive("controller.max_thrust", p.max_thrust),
                   detail::requirePositive("controller.max_tilt", p.max_tilt),
                   detail::requirePositive("controller.max_torque", p.max_torque),
                   detail::requirePositive("quadrotor.mass", vehicle.mass),
                   detail::requirePositive("quadrotor.inertia", vehicle.inertia),
                   detail::requirePositive("quadrotor.gravity", vehicle.gravity)})
    if (!s) return s.error();
  if (p.max_tilt >= M_PI / 2) return makeError("controller.max_tilt: must be below pi/2 rad");
  const double hover = vehicle.mass * vehicle.gravity;
  if (p.min_thrust > hover || p.max_thrust < hover)
    return makeError("controller.min_thrust/max_thrust: range must contain the hover thrust m*g = " +
                     detail::formatNumber(hover) + " N");
  return QuadrotorController(p, vehicle);
}

Result<QuadrotorControl> QuadrotorController::compute(const QuadrotorState& state,
                                                      const QuadrotorReference& ref) const {
  if (!isFinite(state)) return makeError("state: must be finite with a unit attitude quaternion");
  if (!ref.position.allFinite() || !ref.velocity.allFinite() || !std::isfinite(ref.yaw))
    return makeError("reference: position, velocity and yaw must be finite");

  const double m = vehicle_.mass;
  const Eigen::Vector3d e = state.position - ref.position;      // ξ_e
  const Eigen::Vector3d e_dot = state.velocity - ref.velocity;  // ξ̇_e
  const Eigen::Vector3d& Kp = params_.kp_translation;
  const Eigen::Vector3d& Kd = params_.kd_translation;

  // Eq. 5, translation: F_u = m·g − K_dt·ς_βd(ξ̇_e) − K_pt·ς_βp(K_dt·ξ_e + ξ̇_e).
  Eigen::Vector3d force = Eigen::Vector3d(0.0, 0.0, m * vehicle_.gravity) -
                          Kd.cwiseProduct(saturate(e_dot, params_.beta_d)) -
                          Kp.cwiseProduct(saturate(Kd.cwiseProduct(e) + e_dot, params_.beta_p));
  force = limitTilt(force, params_.max_tilt, 0.1 * m * vehicle_.gravity);

  QuadrotorControl out;
  out.force = force;
  out.desired_attitude = attitudeFromThrustAndYaw(force, ref.yaw);

  // u: F_u projected on the current body z axis, so that F_u → F_th as q → q_d.
  const Eigen::Vector3d z_body = state.attitude * Eigen::Vector3d::UnitZ();
  out.input.thrust = std::clamp(force.dot(z_body), params_.min_thrust, params_.max_thrust);

  // Eq. 5, attitude: τ = Ω × JΩ − K_dθ·Ω_e − K_pθ·2·ln(q_e), q_e = q_d* ⊗ q with w ≥ 0.
  const Eigen::Quaterniond q_e = shortestHemisphere(out.desired_attitude.conjugate() * state.attitude);
  const Eigen::Vector3d& omega = state.angular_velocity;
  const Eigen::Vector3d J_omega = vehicle_.inertia.cwiseProduct(omega);
  const Eigen::Vector3d torque = omega.cross(J_omega) -
                                 params_.kd_attitude.cwiseProduct(omega) -
                                 params_.kp_attitude.cwiseProduct(2.0 * quaternionLog(q_e));
  out.input.torque = torque.cwiseMax(-params_.max_torque).cwiseMin(params_.max_torque);
  return out;
}

}  // namespace airground::control
