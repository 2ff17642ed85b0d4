#include "airground/mission/coordinator_node.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "airground/control/geometry/polygon2d.h"

namespace airground::mission {
namespace {

// Added to D for a pair whose robot already gave that target up: larger than any distance
// in an area, so an allocator makes such a pair only when it has nothing else to give,
// and the coordinator then drops it.
constexpr double kGaveUpPenalty = 1e6;

const std::string kCoordinator = "coordinator";

double distanceToBorder(const Polygon& area, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < area.size(); ++i)
    d = std::min(d, control::distanceToSegment(p, area[i], area[(i + 1) % area.size()]));
  return d;
}

}  // namespace

CoordinatorNode::CoordinatorNode(Bus& bus, std::vector<std::string> ugvs, std::unique_ptr<TaskAllocator> allocator,
                                 Polygon area, CoordinatorParams params)
    : bus_(bus), ugvs_(std::move(ugvs)), allocator_(std::move(allocator)), area_(std::move(area)), params_(params) {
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
    if (e.outcome == TaskOutcome::kAbandoned) return;  // our own
    if (!targets_.count(e.target_id) || reached_.count(e.target_id) || abandoned_.count(e.target_id)) return;
    onTaskEnd(e);
    if (reaching_) allocate(e.stamp_ns);  // paper: update the whole allocation on every reach
  });
  // A robot first heard of during the reaching phase (a restarted coordinator gets the
  // phase and the targets from their writers' history before any pose) was left out of
  // the round: allocate again with it.
  for (const auto& ugv : ugvs_)
    bus_.subscribe<RobotPose>(topics::pose(ugv), [this](const RobotPose& p) {
      const bool first = positions_.count(p.robot) == 0;
      positions_[p.robot] = p.position;
      if (first && reaching_ && !lost_.count(p.robot)) allocate(p.stamp_ns);
    });
  // A ground robot's process lost (its liveliness lease ran out) gets no task, and its
  // target goes to the others at once (Algorithm 1 re-run); back, it rejoins.
  bus_.subscribe<NodeStatus>(topics::nodes(), [this](const NodeStatus& s) {
    if (std::find(ugvs_.begin(), ugvs_.end(), s.node) == ugvs_.end()) return;
    const bool was_lost = lost_.count(s.node) > 0;
    if (s.state == NodeStatus::State::kLost || s.state == NodeStatus::State::kStopped)
      lost_.insert(s.node);
    else
      lost_.erase(s.node);
    if (reaching_ && was_lost != (lost_.count(s.node) > 0)) allocate(s.stamp_ns);
  });
}

std::vector<PeriodicTask> CoordinatorNode::tasks() {
  return {{"coordinator/republish", params_.republish_rate, [this](TimeNs now) {
             if (reaching_ && round_ > 0) publishCurrent(now);
           }}};
}

void CoordinatorNode::onTaskEnd(const ReachedEvent& e) {
  if (e.outcome == TaskOutcome::kReached) {
    reached_.insert(e.target_id);
    return;
  }
  gave_up_.insert({e.robot, e.target_id});
  for (const auto& ugv : ugvs_)
    if (!gave_up_.count({ugv, e.target_id})) return;  // someone is left to try
  abandoned_.insert(e.target_id);
  bus_.publish(topics::reached(), ReachedEvent{e.stamp_ns, kCoordinator, e.target_id, TaskOutcome::kAbandoned, {}});
}

void CoordinatorNode::allocate(TimeNs now) {
  std::vector<std::string> robots;
  std::vector<Eigen::Vector2d> robot_xy;
  for (const auto& ugv : ugvs_) {
    auto it = positions_.find(ugv);
    if (it == positions_.end()) continue;  // not heard from yet: no task this round
    if (lost_.count(ugv)) continue;        // its process is gone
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

  Eigen::MatrixXd d = distanceMatrix(robot_xy, target_xy);
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = 0; j < open.size(); ++j)
      if (gave_up_.count({robots[i], open[j]})) d(Eigen::Index(i), Eigen::Index(j)) += kGaveUpPenalty;

  ++round_;
  current_.clear();
  for (const auto& ugv : ugvs_) current_[ugv] = Assignment{now, round_, ugv, -1, {}, false};
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ways;  // busy robots' straight ways
  std::vector<bool> busy(robots.size(), false);
  for (const RobotTask& task : allocator_->allocate(d)) {
    const auto i = static_cast<std::size_t>(task.robot);
    const auto j = static_cast<std::size_t>(task.target);
    if (gave_up_.count({robots[i], open[j]})) continue;
    Assignment& a = current_[robots[i]];
    a.target_id = open[j];
    a.goal = targets_[a.target_id];
    busy[i] = true;
    ways.emplace_back(robot_xy[i], target_xy[j]);
  }
  std::vector<Eigen::Vector2d> taken;  // parking spots given this round
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (busy[i]) continue;
    if (const auto spot = parkingSpot(robot_xy[i], target_xy, ways, taken)) {
      Assignment& a = current_[robots[i]];
      a.park = true;
      a.goal = {spot->x(), spot->y(), 0.0};
      taken.push_back(*spot);
    }
  }
  publishCurrent(now);
}

std::optional<Eigen::Vector2d> CoordinatorNode::parkingSpot(
    const Eigen::Vector2d& at, const std::vector<Eigen::Vector2d>& open,
    const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& ways,
    const std::vector<Eigen::Vector2d>& taken) const {
  auto clearOfTargets = [&](const Eigen::Vector2d& p) {
    for (const auto& t : open)
      if ((p - t).norm() < params_.park_clearance) return false;
    return true;
  };
  if (clearOfTargets(at)) return std::nullopt;  // in nobody's way: stay
  auto allowed = [&](const Eigen::Vector2d& p) {
    if (!area_.empty() && (!control::pointInPolygon(area_, p) || distanceToBorder(area_, p) < params_.park_border_margin))
      return false;
    for (const auto& s : taken)
      if ((p - s).norm() < params_.park_spacing) return false;
    return clearOfTargets(p);
  };
  auto offTheWays = [&](const Eigen::Vector2d& p) {
    for (const auto& [from, to] : ways)
      if (control::distanceToSegment(p, from, to) < params_.park_corridor) return false;
    return true;
  };
  // The nearest allowed spot, on rings around the robot; off the busy ways when there is
  // one at most park_detour farther.
  std::optional<Eigen::Vector2d> fallback;
  double fallback_r = 0.0;
  const int rings = static_cast<int>(std::floor(params_.park_search_radius / params_.park_search_step));
  for (int k = 1; k <= rings; ++k) {
    const double r = k * params_.park_search_step;
    if (fallback && r > fallback_r + params_.park_detour) break;
    for (int a = 0; a < params_.park_search_directions; ++a) {
      const double angle = 2.0 * M_PI * a / params_.park_search_directions;
      const Eigen::Vector2d p = at + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      if (!allowed(p)) continue;
      if (offTheWays(p)) return p;
      if (!fallback) fallback = p, fallback_r = r;
    }
  }
  return fallback;
}

void CoordinatorNode::publishCurrent(TimeNs now) {
  for (const auto& ugv : ugvs_) {
    Assignment a = current_[ugv];
    a.stamp_ns = now;
    bus_.publish(topics::assignment(ugv), a);
  }
}

}  // namespace airground::mission
