#include "airground/control/quadrotor/quadrotor_model.h"

#include <cmath>

#include "../validation.h"

namespace airground::control {
namespace {

// Time derivative of the state, packed as (ξ, ξ̇, q(w,x,y,z), Ω).
using Packed = Eigen::Matrix<double, 13, 1>;

Packed pack(const QuadrotorState& s) {
  Packed x;
  x << s.position, s.velocity, s.attitude.w(), s.attitude.vec(), s.angular_velocity;
  return x;
}

QuadrotorState unpack(const Packed& x) {
  QuadrotorState s;
  s.position = x.segment<3>(0);
  s.velocity = x.segment<3>(3);
  s.attitude = Eigen::Quaterniond(x(6), x(7), x(8), x(9)).normalized();
  s.angular_velocity = x.segment<3>(10);
  return s;
}

Packed derivative(const QuadrotorParams& p, const Packed& x, const QuadrotorInput& u,
                  const QuadrotorDisturbance& d) {
  const Eigen::Quaterniond q(x(6), x(7), x(8), x(9));
  const Eigen::Vector3d omega = x.segment<3>(10);
  const Eigen::Vector3d J = p.inertia;
  // Eq. 1 in the z-up frame I: m·ξ̈ = q ⊗ F_th ⊗ q* − m·g·e_z + ζ_p, with F_th of eq. 3.
  const Eigen::Vector3d thrust_inertial = q.normalized() * Eigen::Vector3d(0.0, 0.0, u.thrust);
  const Eigen::Vector3d accel =
      (thrust_inertial + d.force) / p.mass - Eigen::Vector3d(0.0, 0.0, p.gravity);
  // Eq. 2: J·Ω̇ = τ − Ω × JΩ + ζ_Ω.
  const Eigen::Vector3d J_omega = J.cwiseProduct(omega);
  const Eigen::Vector3d omega_dot = (u.torque - omega.cross(J_omega) + d.torque).cwiseQuotient(J);
  // Attitude kinematics, Ω in B: q̇ = ½ q ⊗ (0, Ω).
  const Eigen::Quaterniond q_dot_half = q * Eigen::Quaterniond(0.0, omega.x(), omega.y(), omega.z());
  Packed dx;
  dx << x.segment<3>(3), accel, 0.5 * q_dot_half.w(), 0.5 * q_dot_half.vec(), omega_dot;
  return dx;
}

}  // namespace

bool isFinite(const QuadrotorState& s) {
  return s.position.allFinite() && s.velocity.allFinite() && s.attitude.coeffs().allFinite() &&
         s.angular_velocity.allFinite() && std::abs(s.attitude.norm() - 1.0) < 1e-6;
}

Result<QuadrotorModel> QuadrotorModel::create(const QuadrotorParams& params) {
  for (Status s : {detail::requirePositive("quadrotor.mass", params.mass),
                   detail::requirePositive("quadrotor.inertia", params.inertia),
                   detail::requirePositive("quadrotor.gravity", params.gravity),
                   detail::requirePositive("quadrotor.max_integration_step",
                                           params.max_integration_step)})
    if (!s) return s.error();
  return QuadrotorModel(params);
}

Result<QuadrotorState> QuadrotorModel::step(const QuadrotorState& state,
                                            const QuadrotorInput& input,
                                            const QuadrotorDisturbance& disturbance,
                                            double dt) const {
  if (Status s = detail::requirePositive("dt", dt); !s) return s.error();
  if (!isFinite(state)) return makeError("state: must be finite with a unit attitude quaternion");
  if (!std::isfinite(input.thrust) || !input.torque.allFinite())
    return makeError("input: thrust and torque must be finite");
  if (!disturbance.force.allFinite() || !disturbance.torque.allFinite())
    return makeError("disturbance: force and torque must be finite");

  const int substeps = static_cast<int>(std::ceil(dt / params_.max_integration_step - 1e-9));
  const double h = dt / substeps;
  Packed x = pack(state);
  for (int i = 0; i < substeps; ++i) {
    // Classical RK4; the quaternion is re-normalised after every sub-step.
    const Packed k1 = derivative(params_, x, input, disturbance);
    const Packed k2 = derivative(params_, x + 0.5 * h * k1, input, disturbance);
    const Packed k3 = derivative(params_, x + 0.5 * h * k2, input, disturbance);
    const Packed k4 = derivative(params_, x + h * k3, input, disturbance);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    x.segment<4>(6).normalize();
  }
  return unpack(x);
}

}  // namespace airground::control
