#pragma once
// The ground control station: listens to everything and keeps the mission's record, the
// raw material of the CSV logs, the plots, summary.json and report.html. In the twin it
// also reads the ground truth (true poses and the world) to score the run: estimate
// errors, tracking error, distances travelled and collisions.
//
// Subscribes: every robot's true_pose, uav/desired_pose, uav/cmd_actuators,
// <ugv>/cmd_vel, <ugv>/assignment, targets/observations, targets/list, targets/reached,
// mission/phase. Publishes nothing.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "airground/mission/bus.h"
#include "airground/mission/node.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct GcsParams {
  double log_rate = 50.0;  ///< Hz, rate of the state logs and of the collision checks
};

/// Everything the ground station saw, in time order per stream.
struct MissionRecord {
  struct UavSample {
    double t = 0.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< true
    Eigen::Vector3d desired = Eigen::Vector3d::Zero();
    double yaw = 0.0;
    Phase phase = Phase::kIdle;
  };
  struct UgvSample {
    double t = 0.0;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< true
    double yaw = 0.0;
    double linear = 0.0, angular = 0.0;                 ///< last command
  };
  struct Collision {
    double t = 0.0;
    std::string robot;
    std::string with;  ///< "obstacles[k]" or another robot's name
  };
  std::vector<UavSample> uav;
  std::map<std::string, std::vector<UgvSample>> ugvs;
  std::vector<ActuatorCommand> uav_commands;
  std::vector<TargetObservation> observations;
  std::vector<Assignment> assignments;
  std::vector<ReachedEvent> task_ends;
  std::vector<MissionPhase> phases;
  std::vector<Collision> collisions;
  TargetList targets;  ///< the latest list
  std::map<std::string, double> distance_travelled;  ///< m, true path length per robot
};

class GcsNode final : public Node {
public:
  GcsNode(Bus& bus, const World& world, GcsParams params = {});
  std::string name() const override { return "gcs"; }
  std::vector<PeriodicTask> tasks() override;
  const MissionRecord& record() const { return record_; }

private:
  void sample(TimeNs now);
  void checkCollisions(double t);

  const World& world_;
  GcsParams params_;
  MissionRecord record_;
  std::map<std::string, RobotPose> truth_;
  std::map<std::string, Eigen::Vector3d> last_logged_;
  std::map<std::string, VelocityCommand> last_command_;
  std::map<std::string, bool> in_contact_;
  RobotPose desired_;
  Phase phase_ = Phase::kIdle;
};

}  // namespace airground::mission
