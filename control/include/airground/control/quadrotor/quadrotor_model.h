#pragma once
// Rigid-body quadrotor of the paper's eqs. 1–3: thrust u along the body z axis, torques τ,
// inertia J, external disturbances ζ_p (force, in I) and ζ_Ω (torque, in B).
//
// Frames: I is inertial with z up, B is the body (x forward, y left, z up). The paper writes
// gravity as +m·g·e_z in eq. 1 with its own sign convention; in the z-up frame I gravity
// pulls along −e_z, so here m·ξ̈ = R(q)·[0 0 u]ᵀ − m·g·e_z + ζ_p, and the controller's
// F_u = m·g·e_z − … (eq. 5) points up at hover, as in the paper.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "airground/core/result.h"

namespace airground::control {

/// Physical parameters. Defaults: a Parrot AR.Drone 2.0 class indoor quadrotor.
struct QuadrotorParams {
  double mass = 0.42;  ///< m_q [kg]; AR.Drone 2.0 with indoor hull ≈ 0.42 kg
  /// Diagonal of the inertia matrix J in B [kg·m²] (order of magnitude reported for the
  /// AR.Drone 2.0 in identification papers).
  Eigen::Vector3d inertia{2.4e-3, 2.4e-3, 4.5e-3};
  double gravity = 9.81;  ///< g [m/s²]
  /// Longest RK4 sub-step [s]; step() splits its dt so that integration runs at ≥ 500 Hz.
  double max_integration_step = 1.0 / 500.0;
};

/// State of eqs. 1–2. attitude is the rotation from B to I.
struct QuadrotorState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< ξ_q in I [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< ξ̇_q in I [m/s]
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< q, unit, B→I
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< Ω in B [rad/s]
};

/// Control input of eqs. 1–3.
struct QuadrotorInput {
  double thrust = 0.0;                                ///< u_q along z_B [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();   ///< τ_q in B [N·m]
};

/// External disturbances of eqs. 1–2 (wind gusts, contact, model error).
struct QuadrotorDisturbance {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< ζ_p in I [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< ζ_Ω in B [N·m]
};

/// True when every component is finite and the attitude has unit norm (to 1e-6).
bool isFinite(const QuadrotorState& state);

class QuadrotorModel {
public:
  /// Fails with a one-line message naming the field when a parameter is not positive/finite.
  static Result<QuadrotorModel> create(const QuadrotorParams& params = {});

  const QuadrotorParams& params() const { return params_; }

  /// Advances the state by dt [s] with classical RK4 in ceil(dt / max_integration_step) equal
  /// sub-steps, input and disturbance held constant; the attitude is re-normalised after
  /// each sub-step. Fails (naming the argument) on a non-finite state, input or disturbance
  /// or a dt that is not positive and finite.
  Result<QuadrotorState> step(const QuadrotorState& state, const QuadrotorInput& input,
                              const QuadrotorDisturbance& disturbance, double dt) const;

private:
  explicit QuadrotorModel(const QuadrotorParams& params) : params_(params) {}
  QuadrotorParams params_;
};

}  // namespace airground::control
