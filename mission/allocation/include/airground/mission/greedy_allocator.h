#pragma once
// Paper Algorithm 1 ("continuous task allocation"): while D is not empty, take its minimal
// entry (i, j), send target j to robot i, remove row i and column j. Equal entries go to
// the first in row-major order, so the result does not depend on the platform.
//
// Implemented by one sort of all entries and one pass that skips removed rows and columns:
// the same pairs as the literal loop, in O(nm log nm) instead of O(min(n,m)·nm).

#include "airground/mission/task_allocator.h"

namespace airground::mission {

class GreedyAllocator final : public TaskAllocator {
public:
  std::string name() const override { return "greedy"; }
  std::vector<RobotTask> allocate(const Eigen::MatrixXd& distances) const override;
};

}  // namespace airground::mission
