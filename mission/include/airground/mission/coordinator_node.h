#pragma once
// The coordinator (on board the UAV in the paper, section III-B-1): once the mission enters
// the reaching phase it allocates the known, unfinished targets to the ground robots with
// a TaskAllocator on the distance matrix D, and re-runs the whole allocation every time a
// robot's task ends (reached or given up) and whenever new targets arrive. Each round it
// publishes one Assignment per robot (target −1: no task) on <robot>/assignment.
//
// Subscribes: targets/list, <ugv>/pose, targets/reached, mission/phase.
// Publishes:  <ugv>/assignment (on every round, and the current round again at
//             `republish_rate` so a robot that missed one catches up over a lossy bus).

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "airground/mission/bus.h"
#include "airground/mission/node.h"
#include "airground/mission/task_allocator.h"

namespace airground::mission {

struct CoordinatorParams {
  double republish_rate = 1.0;  ///< Hz
};

class CoordinatorNode final : public Node {
public:
  CoordinatorNode(Bus& bus, std::vector<std::string> ugvs, std::unique_ptr<TaskAllocator> allocator,
                  CoordinatorParams params = {});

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

  Bus& bus_;
  std::vector<std::string> ugvs_;
  std::unique_ptr<TaskAllocator> allocator_;
  CoordinatorParams params_;

  bool reaching_ = false;
  std::map<int, Vector3> targets_;  ///< known targets by marker id (ordered: deterministic D)
  std::map<std::string, Vector3> positions_;
  std::set<int> reached_, abandoned_;
  std::map<std::string, Assignment> current_;
  std::uint32_t round_ = 0;
};

}  // namespace airground::mission
