#pragma once
// The coordinator (on board the UAV in the paper, section III-B-1): once the mission enters
// the reaching phase it allocates the known, unfinished targets to the ground robots with
// a TaskAllocator on the distance matrix D, and re-runs the whole allocation every time a
// robot's task ends (reached or given up) and whenever new targets arrive. Each round it
// publishes one Assignment per robot (target −1: no task) on <robot>/assignment.
//
// Two rules beyond the paper keep the ground robots from standing in each other's way:
// - a robot left without a task that stands within `park_clearance` of a target still
//   open is sent to park at the nearest spot inside the area clear of every open target
//   (and, when possible, off the straight ways of the busy robots to their goals);
// - a robot that gives a target up is not given that target again; the target stays open
//   for the others and is abandoned (a kAbandoned event) only once every robot gave it up.
//
// A ground robot reported lost on airground/nodes (its process died or its link is cut;
// only a DDS bus reports it) gets no task until it is back; its target is re-allocated.
// Restarted, the coordinator resumes from what a DDS bus keeps for late joiners: the
// phase, the target list and the task ends (their writers, the UAV and the robots, live
// on); its rounds start from 1 again, and the robots take them as newer by their stamps.
//
// Subscribes: targets/list, <ugv>/odom, targets/reached, mission/phase, airground/nodes.
// Publishes:  <ugv>/assignment (on every round, and the current round again at
//             `republish_rate` so a robot that missed one catches up over a lossy bus),
//             targets/reached (kAbandoned only).

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "airground/mission/bus.h"
#include "airground/mission/node.h"
#include "airground/mission/task_allocator.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct CoordinatorParams {
  double republish_rate = 1.0;  ///< Hz
  /// An idle robot closer than this to an open target parks away from it (m): the reach
  /// radius (0.15) plus two TurtleBot footprints (2 × 0.105) and the planner's margin.
  double park_clearance = 0.5;
  /// Least distance from a parking spot to the area's border (m).
  double park_border_margin = 0.25;
  /// Least distance between two parking spots of one round (m).
  double park_spacing = 0.4;
  /// Preferred least distance from a parking spot to a busy robot's straight way (m).
  double park_corridor = 0.3;
  /// How much farther than the nearest allowed spot a spot off those ways may be (m).
  double park_detour = 0.5;
  double park_search_step = 0.1;    ///< m, rings of candidate spots around the robot…
  double park_search_radius = 3.0;  ///< …out to this distance
  int park_search_directions = 16;  ///< candidates per ring
};

class CoordinatorNode final : public Node {
public:
  /// `area` bounds the parking spots (empty: unbounded).
  CoordinatorNode(Bus& bus, std::vector<std::string> ugvs, std::unique_ptr<TaskAllocator> allocator,
                  Polygon area = {}, CoordinatorParams params = {});

  std::string name() const override { return "coordinator"; }
  std::vector<PeriodicTask> tasks() override;

  /// Allocation rounds done so far.
  std::uint32_t rounds() const { return round_; }
  /// Targets whose task ended, by outcome.
  const std::set<int>& reachedTargets() const { return reached_; }
  const std::set<int>& abandonedTargets() const { return abandoned_; }

private:
  void allocate(TimeNs now);
  void publishCurrent(TimeNs now);
  void onTaskEnd(const ReachedEvent& e);
  /// Where `robot`, idle at `at`, should wait; nullopt: where it is.
  std::optional<Eigen::Vector2d> parkingSpot(const Eigen::Vector2d& at, const std::vector<Eigen::Vector2d>& open,
                                             const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& ways,
                                             const std::vector<Eigen::Vector2d>& taken) const;

  Bus& bus_;
  std::vector<std::string> ugvs_;
  std::unique_ptr<TaskAllocator> allocator_;
  Polygon area_;
  CoordinatorParams params_;

  bool reaching_ = false;
  std::map<int, Vector3> targets_;  ///< known targets by marker id (ordered: deterministic D)
  std::map<std::string, Vector3> positions_;
  std::set<int> reached_, abandoned_;
  std::set<std::pair<std::string, int>> gave_up_;  ///< (robot, target) pairs that failed
  std::set<std::string> lost_;  ///< ground robots whose process is lost (NodeStatus)
  std::map<std::string, Assignment> current_;
  std::uint32_t round_ = 0;
};

}  // namespace airground::mission
