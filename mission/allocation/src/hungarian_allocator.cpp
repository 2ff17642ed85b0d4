#include "airground/mission/hungarian_allocator.h"

#include <algorithm>
#include <limits>

namespace airground::mission {
namespace {

// Minimal-cost assignment of every row of `cost` (rows ≤ cols) to a distinct column.
// Rows are added one at a time; each addition finds a shortest augmenting path under
// reduced costs cost(i,j) − u(i) − v(j) (Dijkstra over columns) and updates the
// potentials so that reduced costs stay non-negative. Returns the column of each row.
std::vector<Eigen::Index> assignRows(const Eigen::MatrixXd& cost) {
  const Eigen::Index n = cost.rows();
  const Eigen::Index m = cost.cols();
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based with column 0 as the virtual start of each augmenting path.
  std::vector<double> u(static_cast<std::size_t>(n + 1), 0.0);
  std::vector<double> v(static_cast<std::size_t>(m + 1), 0.0);
  std::vector<Eigen::Index> row_of_col(static_cast<std::size_t>(m + 1), 0);
  std::vector<Eigen::Index> prev_col(static_cast<std::size_t>(m + 1), 0);
  std::vector<double> min_slack(static_cast<std::size_t>(m + 1));
  std::vector<bool> used(static_cast<std::size_t>(m + 1));
  auto at = [](auto& vec, Eigen::Index k) -> decltype(auto) { return vec[static_cast<std::size_t>(k)]; };

  for (Eigen::Index i = 1; i <= n; ++i) {
    at(row_of_col, 0) = i;
    Eigen::Index col = 0;
    std::fill(min_slack.begin(), min_slack.end(), inf);
    std::fill(used.begin(), used.end(), false);
    do {
      at(used, col) = true;
      const Eigen::Index row = at(row_of_col, col);
      double delta = inf;
      Eigen::Index next = 0;
      for (Eigen::Index j = 1; j <= m; ++j) {
        if (at(used, j)) continue;
        const double reduced = cost(row - 1, j - 1) - at(u, row) - at(v, j);
        if (reduced < at(min_slack, j)) {
          at(min_slack, j) = reduced;
          at(prev_col, j) = col;
        }
        if (at(min_slack, j) < delta) {
          delta = at(min_slack, j);
          next = j;
        }
      }
      for (Eigen::Index j = 0; j <= m; ++j) {
        if (at(used, j)) {
          at(u, at(row_of_col, j)) += delta;
          at(v, j) -= delta;
        } else {
          at(min_slack, j) -= delta;
        }
      }
      col = next;
    } while (at(row_of_col, col) != 0);
    do {  // flip the augmenting path
      const Eigen::Index prev = at(prev_col, col);
      at(row_of_col, col) = at(row_of_col, prev);
      col = prev;
    } while (col != 0);
  }

  std::vector<Eigen::Index> col_of_row(static_cast<std::size_t>(n), -1);
  for (Eigen::Index j = 1; j <= m; ++j)
    if (at(row_of_col, j) != 0) col_of_row[static_cast<std::size_t>(at(row_of_col, j) - 1)] = j - 1;
  return col_of_row;
}

}  // namespace

std::vector<RobotTask> HungarianAllocator::allocate(const Eigen::MatrixXd& distances) const {
  std::vector<RobotTask> tasks;
  if (distances.size() == 0) return tasks;
  if (distances.rows() <= distances.cols()) {
    const auto col_of_row = assignRows(distances);
    for (std::size_t i = 0; i < col_of_row.size(); ++i)
      tasks.push_back({static_cast<int>(i), static_cast<int>(col_of_row[i])});
  } else {  // more robots than targets: assign every target to a robot instead
    const auto robot_of_target = assignRows(distances.transpose());
    for (std::size_t j = 0; j < robot_of_target.size(); ++j)
      tasks.push_back({static_cast<int>(robot_of_target[j]), static_cast<int>(j)});
    std::sort(tasks.begin(), tasks.end(), [](const RobotTask& a, const RobotTask& b) { return a.robot < b.robot; });
  }
  return tasks;
}

}  // namespace airground::mission
