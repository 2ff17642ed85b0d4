#pragma once
// Unicycle ground robot of the paper's eq. 4, ξ̇ = v·(cos ψ, sin ψ), ψ̇ = ω, with the speed
// and acceleration limits of a real base. Defaults: TurtleBot3 Burger.

#include <Eigen/Core>

#include "airground/core/result.h"

namespace airground::control {

/// Planar pose in I: position [m] and heading ψ [rad] about e_z (x forward in B).
struct Pose2D {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

/// Body velocities U = (v, ω) of eq. 4: commands, and what the robot currently does.
struct VelocityCommand {
  double linear = 0.0;   ///< v along x_B [m/s]
  double angular = 0.0;  ///< ω about z_B [rad/s], positive turning left
};

struct UnicycleState {
  Pose2D pose;
  VelocityCommand velocity;  ///< the velocities the base is currently moving at
};

/// Limits of the base. Defaults: TurtleBot3 Burger (ROBOTIS specification, and the
/// acceleration limits of its Nav2 configuration).
struct UnicycleParams {
  double max_linear_speed = 0.22;         ///< |v| bound [m/s]
  double max_angular_speed = 2.84;        ///< |ω| bound [rad/s]
  double max_linear_acceleration = 2.5;   ///< |v̇| bound [m/s²]
  double max_angular_acceleration = 3.2;  ///< |ω̇| bound [rad/s²]
};

class UnicycleModel {
public:
  /// Fails naming the field when a limit is not positive and finite.
  static Result<UnicycleModel> create(const UnicycleParams& params = {});

  const UnicycleParams& params() const { return params_; }

  /// Advances by dt [s]: each velocity moves toward the command by at most its
  /// acceleration limit times dt and is clamped to its speed limit; the pose follows eq. 4
  /// integrated exactly along the arc of the step's mean (v, ω). A non-finite command is
  /// read as a stop. Fails, naming the argument, on a non-finite state or a dt that is not
  /// positive and finite.
  Result<UnicycleState> step(const UnicycleState& state, const VelocityCommand& command,
                             double dt) const;

private:
  explicit UnicycleModel(const UnicycleParams& params) : params_(params) {}
  UnicycleParams params_;
};

/// Pose reached from start by moving at constant (v, ω) for t seconds (eq. 4, exact).
Pose2D integrateArc(const Pose2D& start, double v, double omega, double t);

/// Angle wrapped to (−π, π].
double wrapAngle(double angle);

}  // namespace airground::control
