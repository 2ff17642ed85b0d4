#pragma once
// The twin's sim node: stands in for the robots' hardware and the motion-capture system.
// It integrates the true quadrotor (paper eqs. 1–3, RK4) and unicycles (eq. 4) under the
// latest actuator and velocity commands, and publishes what real sensors would give:
// motion-capture poses with noise, LiDAR scans (the world's obstacles and the other
// ground robots), and the UAV's camera frames. Ground truth goes out on <robot>/true_pose
// for the ground station's scoring only.
//
// Subscribes: uav/cmd_actuators, <ugv>/cmd_vel.
// Publishes:  <robot>/pose, <robot>/true_pose, <ugv>/scan, uav/camera/image.

#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "airground/control/ground/obstacle_field.h"
#include "airground/control/ground/scan_simulator.h"
#include "airground/control/ground/unicycle_model.h"
#include "airground/control/quadrotor/quadrotor_model.h"
#include "airground/mission/bus.h"
#include "airground/mission/node.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct SimParams {
  double velocity_noise = 0.005;          ///< m/s, std of the motion-capture velocity
  double angular_velocity_noise = 0.005;  ///< rad/s, std of the rate the robots' IMUs give
};

/// Renders the UAV's camera at pose ITC (camera in I), moving at `velocity` (I, m/s, for
/// motion blur), into `frame` (width, height, step and data); `index` numbers the frames.
/// The twin's renderer plugs in here.
using CameraRenderer = std::function<void(const Eigen::Isometry3d& i_T_c, const Eigen::Vector3d& velocity,
                                          std::uint64_t index, CameraFrame& frame)>;

class SimNode final : public Node {
public:
  /// Fails naming the world field when a robot's parameters are out of the models' range.
  static Result<std::unique_ptr<SimNode>> create(Bus& bus, const World& world, SimParams params = {},
                                                 CameraRenderer camera = {});

  std::string name() const override { return "sim"; }
  std::vector<PeriodicTask> tasks() override;

  /// Set when a model step failed (a non-finite state): the run cannot go on.
  const std::optional<std::string>& failure() const { return failure_; }
  const control::QuadrotorState& uavState() const { return uav_; }
  const control::UnicycleState& ugvState(std::size_t i) const { return ugvs_[i].state; }

private:
  struct Ugv {
    std::string name;
    double radius;
    control::UnicycleModel model;
    control::UnicycleState state;
    control::VelocityCommand command;
    TimeNs command_at = 0;  ///< the sim's time when `command` came
  };
  SimNode(Bus& bus, const World& world, SimParams params, CameraRenderer camera,
          control::QuadrotorModel uav_model, std::vector<Ugv> ugvs, control::ScanSimulator scanner);

  /// One step of every model from now_; a ground robot whose newest command is older than
  /// the world's mission.command_timeout is stopped first (its base's time-out).
  void stepDynamics(double dt);
  void publishMotionCapture(TimeNs now);
  void publishScans(TimeNs now);
  void publishCameraFrame(TimeNs now);

  Bus& bus_;
  const World& world_;
  SimParams params_;
  CameraRenderer camera_;
  control::QuadrotorModel uav_model_;
  control::QuadrotorState uav_;
  control::QuadrotorInput uav_input_;
  std::vector<Ugv> ugvs_;
  control::ScanSimulator scanner_;
  control::ObstacleField obstacles_;  ///< the world's; the other robots are added per scan
  std::mt19937_64 rng_;
  std::optional<std::string> failure_;
  std::uint64_t frames_ = 0;
  TimeNs now_ = 0;  ///< the dynamics' time: when a command that comes now was received
  /// With a camera clock error (world error_sources time_offset, time_jitter): the UAV's
  /// true states of the last seconds, so that a frame stamped now shows an earlier instant.
  struct PastState {
    TimeNs t;
    control::QuadrotorState state;
  };
  std::deque<PastState> history_;
  std::mt19937_64 clock_rng_;  ///< the jitter's own stream: drawn only when there is jitter
};

/// The world's obstacles as the scan simulator's field.
control::ObstacleField obstacleField(const World& world);

}  // namespace airground::mission
