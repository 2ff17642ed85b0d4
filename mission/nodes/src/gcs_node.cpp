#include "airground/mission/gcs_node.h"

#include <cmath>

namespace airground::mission {
namespace {

Eigen::Vector3d toEigen(const Vector3& v) { return {v.x, v.y, v.z}; }

}  // namespace

GcsNode::GcsNode(Bus& bus, const World& world, GcsParams params) : world_(world), params_(params) {
  auto keep_truth = [this](const RobotPose& p) { truth_[p.robot] = p; };
  bus.subscribe<RobotPose>(topics::truePose(world_.uav.name), keep_truth);
  bus.subscribe<RobotPose>(topics::desiredPose(world_.uav.name), [this](const RobotPose& p) { desired_ = p; });
  bus.subscribe<ActuatorCommand>(topics::actuatorCommand(world_.uav.name),
                                 [this](const ActuatorCommand& c) { record_.uav_commands.push_back(c); });
  for (const auto& ugv : world_.ugvs) {
    bus.subscribe<RobotPose>(topics::truePose(ugv.name), keep_truth);
    bus.subscribe<VelocityCommand>(topics::velocityCommand(ugv.name),
                                   [this](const VelocityCommand& c) { last_command_[c.robot] = c; });
    bus.subscribe<Assignment>(topics::assignment(ugv.name), [this](const Assignment& a) {
      // Log each round once, not its periodic repeats.
      for (auto it = record_.assignments.rbegin(); it != record_.assignments.rend(); ++it)
        if (it->robot == a.robot) {
          if (it->round == a.round) return;
          break;
        }
      record_.assignments.push_back(a);
    });
  }
  bus.subscribe<TargetObservation>(topics::targetObservations(),
                                   [this](const TargetObservation& o) { record_.observations.push_back(o); });
  bus.subscribe<TargetList>(topics::targetList(), [this](const TargetList& l) { record_.targets = l; });
  bus.subscribe<ReachedEvent>(topics::reached(), [this](const ReachedEvent& e) { record_.task_ends.push_back(e); });
  bus.subscribe<MissionPhase>(topics::missionPhase(), [this](const MissionPhase& m) {
    phase_ = m.phase;
    record_.phases.push_back(m);
  });
}

std::vector<PeriodicTask> GcsNode::tasks() {
  return {{"gcs/log", params_.log_rate, [this](TimeNs now) { sample(now); }}};
}

void GcsNode::sample(TimeNs now) {
  const double t = toSeconds(now);
  for (const auto& [robot, pose] : truth_) {
    const Eigen::Vector3d p = toEigen(pose.position);
    auto last = last_logged_.find(robot);
    if (last != last_logged_.end()) record_.distance_travelled[robot] += (p - last->second).norm();
    last_logged_[robot] = p;
    if (robot == world_.uav.name) {
      record_.uav.push_back({t, p, toEigen(desired_.position), yawOf(pose.orientation), phase_});
    } else {
      const VelocityCommand& c = last_command_[robot];
      record_.ugvs[robot].push_back({t, p.head<2>(), yawOf(pose.orientation), c.linear, c.angular});
    }
  }
  checkCollisions(t);
}

void GcsNode::checkCollisions(double t) {
  // A collision is counted once when a ground robot's footprint starts touching something.
  for (std::size_t i = 0; i < world_.ugvs.size(); ++i) {
    const UgvSpec& g = world_.ugvs[i];
    auto it = truth_.find(g.name);
    if (it == truth_.end()) continue;
    const Eigen::Vector2d p(it->second.position.x, it->second.position.y);
    std::string with;
    for (std::size_t k = 0; k < world_.obstacles.size() && with.empty(); ++k)
      if (signedDistance(world_.obstacles[k], p) < g.radius) with = "obstacles[" + std::to_string(k) + "]";
    for (std::size_t j = i + 1; j < world_.ugvs.size() && with.empty(); ++j) {  // each pair once
      auto other = truth_.find(world_.ugvs[j].name);
      if (other == truth_.end()) continue;
      const Eigen::Vector2d q(other->second.position.x, other->second.position.y);
      if ((p - q).norm() < g.radius + world_.ugvs[j].radius) with = world_.ugvs[j].name;
    }
    bool& contact = in_contact_[g.name];
    if (!with.empty() && !contact) record_.collisions.push_back({t, g.name, with});
    contact = !with.empty();
  }
}

}  // namespace airground::mission
