#pragma once
// Position and attitude controller of the paper's eq. 5, with the saturation of eq. 6:
//   F_u = m·g − K_dt·ς_βd(ξ̇_e) − K_pt·ς_βp(K_dt·ξ_e + ξ̇_e)
//   τ   = Ω × JΩ − K_dθ·Ω_e − K_pθ·2·ln(q_e)
// with ξ_e = ξ − ξ_d, ξ̇_e = ξ̇ − ξ̇_d, q_d built from the direction of F_u and the desired
// yaw, q_e = q_d* ⊗ q taken with w ≥ 0 and Ω_e = Ω (the desired body rate is zero: the
// trajectories are slow, |ξ̇_d| ≤ ε). Call compute() once per control period with the
// latest state; it keeps no memory between calls.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "airground/control/quadrotor/quadrotor_model.h"
#include "airground/core/result.h"

namespace airground::control {

/// Gains and limits. The gain matrices of eq. 5 are diagonal; their diagonals are stored.
/// Linearised, the translation loop is m·ë = −K_pt·K_dt·e − (K_pt + K_dt)·ė per axis, so the
/// defaults give a stiffness of 15 N/m, which holds a 0.5 N gust to ≈ 3 cm.
struct QuadrotorControllerParams {
  Eigen::Vector3d kp_translation{5.0, 5.0, 5.0};  ///< diag K_pt [N·s/m]
  Eigen::Vector3d kd_translation{3.0, 3.0, 3.0};  ///< diag K_dt [1/s]
  double beta_p = 1.5;   ///< β_p of ς_βp, bound on K_dt·ξ_e + ξ̇_e [m/s]
  double beta_d = 1.0;   ///< β_d of ς_βd, bound on ξ̇_e [m/s]
  Eigen::Vector3d kp_attitude{1.5, 1.5, 0.6};     ///< diag K_pθ [N·m/rad]
  Eigen::Vector3d kd_attitude{0.11, 0.11, 0.09};  ///< diag K_dθ [N·m·s/rad]
  double min_thrust = 0.0;   ///< [N]
  double max_thrust = 8.0;   ///< [N], about twice the hover thrust of 0.42 kg
  double max_tilt = 0.5;     ///< largest angle between F_u and e_z [rad] (≈ 29°)
  Eigen::Vector3d max_torque{0.2, 0.2, 0.1};  ///< element-wise bound on |τ| [N·m]
};

/// Desired state handed to the controller: ξ_qd(t), ξ̇_qd(t) and the yaw ψ_d.
struct QuadrotorReference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< ξ_qd in I [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< ξ̇_qd in I [m/s]
  double yaw = 0.0;                                    ///< ψ_d about e_z [rad]
};

/// What the controller computed; input is what the vehicle should apply.
struct QuadrotorControl {
  QuadrotorInput input;                                            ///< u_q and τ_q
  Eigen::Vector3d force = Eigen::Vector3d::Zero();                 ///< F_u after the tilt limit, I [N]
  Eigen::Quaterniond desired_attitude = Eigen::Quaterniond::Identity();  ///< q_d, B→I
};

class QuadrotorController {
public:
  /// Fails naming the field when a gain or limit is not positive and finite (or the thrust
  /// range cannot hold the hover thrust m·g).
  static Result<QuadrotorController> create(const QuadrotorControllerParams& params,
                                            const QuadrotorParams& vehicle);

  const QuadrotorControllerParams& params() const { return params_; }

  /// Eq. 5 for one control period. Fails, naming the argument, on a non-finite state or
  /// reference, so no NaN command can leave the controller.
  Result<QuadrotorControl> compute(const QuadrotorState& state,
                                   const QuadrotorReference& reference) const;

private:
  QuadrotorController(const QuadrotorControllerParams& params, const QuadrotorParams& vehicle)
      : params_(params), vehicle_(vehicle) {}
  QuadrotorControllerParams params_;
  QuadrotorParams vehicle_;
};

}  // namespace airground::control
