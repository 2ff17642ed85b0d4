#pragma once
// The optimal assignment: minimal total distance over all one-to-one pairings of
// min(n, m) robots and targets (Kuhn–Munkres, "Hungarian method", in the O(n²m)
// shortest-augmenting-path form with row and column potentials of Jonker & Volgenant,
// 1987). For comparison with the paper's greedy Algorithm 1.

#include "airground/mission/task_allocator.h"

namespace airground::mission {

class HungarianAllocator final : public TaskAllocator {
public:
  std::string name() const override { return "hungarian"; }
  std::vector<RobotTask> allocate(const Eigen::MatrixXd& distances) const override;
};

}  // namespace airground::mission
