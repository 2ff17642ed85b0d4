#include "airground/mission/task_allocator.h"

#include "airground/mission/greedy_allocator.h"
#include "airground/mission/hungarian_allocator.h"

namespace airground::mission {

Eigen::MatrixXd distanceMatrix(const std::vector<Eigen::Vector2d>& robots,
                               const std::vector<Eigen::Vector2d>& targets) {
  Eigen::MatrixXd d(static_cast<Eigen::Index>(robots.size()),
                    static_cast<Eigen::Index>(targets.size()));
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = 0; j < targets.size(); ++j)
      d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (robots[i] - targets[j]).norm();
  return d;
}

double totalDistance(const Eigen::MatrixXd& distances, const std::vector<RobotTask>& tasks) {
  double total = 0.0;
  for (const auto& t : tasks) total += distances(t.robot, t.target);
  return total;
}

Result<std::unique_ptr<TaskAllocator>> makeTaskAllocator(const std::string& name) {
  if (name == "greedy") return std::unique_ptr<TaskAllocator>(std::make_unique<GreedyAllocator>());
  if (name == "hungarian") return std::unique_ptr<TaskAllocator>(std::make_unique<HungarianAllocator>());
  return makeError("--allocator: unknown allocator '" + name + "' (expected greedy or hungarian)");
}

}  // namespace airground::mission
