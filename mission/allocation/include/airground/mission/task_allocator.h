#pragma once
// Allocation of targets to ground robots on the distance matrix D of the paper
// (section III-B-1): D(i, j) = ‖ξ_g_i − ξ̂_T_j‖, n robots (rows) × m targets (columns).
// An allocator gives each robot at most one target and each target at most one robot,
// min(n, m) pairs in all. The coordinator re-runs it on the robots and the targets not yet
// reached every time a robot reaches its target, so with more targets than robots the
// robots that finish take the remaining ones.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "airground/core/result.h"

namespace airground::mission {

/// Robot `robot` (row of D) goes to target `target` (column of D).
struct RobotTask {
  int robot = -1;
  int target = -1;
  bool operator==(const RobotTask& o) const { return robot == o.robot && target == o.target; }
};

class TaskAllocator {
public:
  virtual ~TaskAllocator() = default;
  virtual std::string name() const = 0;
  /// `distances` is D, finite and non-negative. Returns min(n, m) pairs sorted by robot.
  virtual std::vector<RobotTask> allocate(const Eigen::MatrixXd& distances) const = 0;
};

/// D for robots and targets on the ground plane (x, y in I).
Eigen::MatrixXd distanceMatrix(const std::vector<Eigen::Vector2d>& robots,
                               const std::vector<Eigen::Vector2d>& targets);

/// Sum of D over the pairs: the total distance the robots have to drive.
double totalDistance(const Eigen::MatrixXd& distances, const std::vector<RobotTask>& tasks);

/// "greedy" (paper Algorithm 1) or "hungarian" (optimal); an unknown name is an error
/// that names the argument.
Result<std::unique_ptr<TaskAllocator>> makeTaskAllocator(const std::string& name);

}  // namespace airground::mission
