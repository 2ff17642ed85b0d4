#include "airground/mission/greedy_allocator.h"

#include <algorithm>
#include <cstdint>
#include <tuple>

namespace airground::mission {

std::vector<RobotTask> GreedyAllocator::allocate(const Eigen::MatrixXd& distances) const {
  struct Entry {
    double distance;
    std::int32_t robot;
    std::int32_t target;
  };
  const auto n = static_cast<std::int32_t>(distances.rows());
  const auto m = static_cast<std::int32_t>(distances.cols());
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = 0; j < m; ++j) entries.push_back({distances(i, j), i, j});
  // Distance first, then row-major position: the order in which Algorithm 1 finds minima.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.distance, a.robot, a.target) < std::tie(b.distance, b.robot, b.target);
  });

  std::vector<bool> row_removed(static_cast<std::size_t>(n), false);
  std::vector<bool> col_removed(static_cast<std::size_t>(m), false);
  std::vector<RobotTask> tasks;
  const std::size_t pairs = static_cast<std::size_t>(std::min(n, m));
  for (const Entry& e : entries) {
    if (tasks.size() == pairs) break;
    if (row_removed[static_cast<std::size_t>(e.robot)] || col_removed[static_cast<std::size_t>(e.target)]) continue;
    tasks.push_back({e.robot, e.target});
    row_removed[static_cast<std::size_t>(e.robot)] = true;
    col_removed[static_cast<std::size_t>(e.target)] = true;
  }
  std::sort(tasks.begin(), tasks.end(), [](const RobotTask& a, const RobotTask& b) { return a.robot < b.robot; });
  return tasks;
}

}  // namespace airground::mission
