#include "airground/mission/coordinator_node.h"

namespace airground::mission {

CoordinatorNode::CoordinatorNode(Bus& bus, std::vector<std::string> ugvs,
                                 std::unique_ptr<TaskAllocator> allocator, CoordinatorParams params)
    : bus_(bus), ugvs_(std::move(ugvs)), allocator_(std::move(allocator)), params_(params) {
  bus_.subscribe<MissionPhase>(topics::missionPhase(), [this](const MissionPhase& m) {
    const bool was_reaching = reaching_;
    reaching_ = m.phase == Phase::kReaching;
    if (reaching_ && !was_reaching) allocate(m.stamp_ns);
  });
  bus_.subscribe<TargetList>(topics::targetList(), [this](const TargetList& list) {
    bool added = false;
    for (const auto& t : list.targets) {
      added = added || !targets_.count(t.marker_id);
      targets_[t.marker_id] = t.position;
    }
    if (reaching_ && added) allocate(list.stamp_ns);
  });
  bus_.subscribe<ReachedEvent>(topics::reached(), [this](const ReachedEvent& e) {
    if (!targets_.count(e.target_id) || reached_.count(e.target_id) || abandoned_.count(e.target_id)) return;
    (e.outcome == TaskOutcome::kReached ? reached_ : abandoned_).insert(e.target_id);
    if (reaching_) allocate(e.stamp_ns);  // paper: update the whole allocation on every reach
  });
  for (const auto& ugv : ugvs_)
    bus_.subscribe<RobotPose>(topics::pose(ugv), [this](const RobotPose& p) { positions_[p.robot] = p.position; });
}

std::vector<PeriodicTask> CoordinatorNode::tasks() {
  return {{"coordinator/republish", params_.republish_rate, [this](TimeNs now) {
             if (reaching_ && round_ > 0) publishCurrent(now);
           }}};
}

void CoordinatorNode::allocate(TimeNs now) {
  std::vector<std::string> robots;
  std::vector<Eigen::Vector2d> robot_xy;
  for (const auto& ugv : ugvs_) {
    auto it = positions_.find(ugv);
    if (it == positions_.end()) continue;  // not heard from yet: no task this round
    robots.push_back(ugv);
    robot_xy.emplace_back(it->second.x, it->second.y);
  }
  std::vector<int> open;
  std::vector<Eigen::Vector2d> target_xy;
  for (const auto& [id, position] : targets_) {
    if (reached_.count(id) || abandoned_.count(id)) continue;
    open.push_back(id);
    target_xy.emplace_back(position.x, position.y);
  }

  ++round_;
  current_.clear();
  for (const auto& ugv : ugvs_) current_[ugv] = Assignment{now, round_, ugv, -1, {}};
  for (const RobotTask& task : allocator_->allocate(distanceMatrix(robot_xy, target_xy))) {
    Assignment& a = current_[robots[static_cast<std::size_t>(task.robot)]];
    a.target_id = open[static_cast<std::size_t>(task.target)];
    a.goal = targets_[a.target_id];
  }
  publishCurrent(now);
}

void CoordinatorNode::publishCurrent(TimeNs now) {
  for (const auto& ugv : ugvs_) {
    Assignment a = current_[ugv];
    a.stamp_ns = now;
    bus_.publish(topics::assignment(ugv), a);
  }
}

}  // namespace airground::mission
