#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "airground/mission/greedy_allocator.h"
#include "airground/mission/hungarian_allocator.h"

namespace airground::mission {
namespace {

Eigen::MatrixXd randomDistances(int n, int m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coord(0.0, 10.0);
  std::vector<Eigen::Vector2d> robots(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector2d> targets(static_cast<std::size_t>(m));
  for (auto& p : robots) p = {coord(rng), coord(rng)};
  for (auto& p : targets) p = {coord(rng), coord(rng)};
  return distanceMatrix(robots, targets);
}

// Algorithm 1 exactly as the paper writes it, on a shrinking copy of D.
std::vector<RobotTask> literalAlgorithm1(const Eigen::MatrixXd& distances) {
  std::vector<int> rows(static_cast<std::size_t>(distances.rows()));
  std::vector<int> cols(static_cast<std::size_t>(distances.cols()));
  std::iota(rows.begin(), rows.end(), 0);
  std::iota(cols.begin(), cols.end(), 0);
  std::vector<RobotTask> tasks;
  while (!rows.empty() && !cols.empty()) {
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < cols.size(); ++j)
        if (distances(rows[i], cols[j]) < distances(rows[bi], cols[bj])) bi = i, bj = j;
    tasks.push_back({rows[bi], cols[bj]});
    rows.erase(rows.begin() + static_cast<long>(bi));
    cols.erase(cols.begin() + static_cast<long>(bj));
  }
  std::sort(tasks.begin(), tasks.end(), [](const RobotTask& a, const RobotTask& b) { return a.robot < b.robot; });
  return tasks;
}

// The best total over every injective robot→target map (small instances only).
double bruteForceOptimum(const Eigen::MatrixXd& d) {
  const bool transpose = d.rows() > d.cols();
  const Eigen::MatrixXd c = transpose ? Eigen::MatrixXd(d.transpose()) : d;
  std::vector<int> cols(static_cast<std::size_t>(c.cols()));
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (Eigen::Index i = 0; i < c.rows(); ++i) total += c(i, cols[static_cast<std::size_t>(i)]);
    best = std::min(best, total);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

void expectOneToOne(const std::vector<RobotTask>& tasks, const Eigen::MatrixXd& d) {
  ASSERT_EQ(tasks.size(), static_cast<std::size_t>(std::min(d.rows(), d.cols())));
  std::vector<bool> robot_used(static_cast<std::size_t>(d.rows())), target_used(static_cast<std::size_t>(d.cols()));
  for (const auto& t : tasks) {
    EXPECT_FALSE(robot_used[static_cast<std::size_t>(t.robot)]);
    EXPECT_FALSE(target_used[static_cast<std::size_t>(t.target)]);
    robot_used[static_cast<std::size_t>(t.robot)] = target_used[static_cast<std::size_t>(t.target)] = true;
  }
}

TEST(GreedyAllocator, TakesTheGlobalMinimumFirstEvenWhenItCostsMoreInTotal) {
  Eigen::MatrixXd d(2, 2);
  d << 1.0, 2.0,
       3.0, 100.0;
  EXPECT_EQ(GreedyAllocator().allocate(d), (std::vector<RobotTask>{{0, 0}, {1, 1}}));
}

TEST(GreedyAllocator, GivesThePairsOfThePapersAlgorithm1) {
  std::mt19937_64 rng(1);
  for (int k = 0; k < 200; ++k) {
    const Eigen::MatrixXd d = randomDistances(1 + k % 7, 1 + (k * 5) % 11, rng);
    EXPECT_EQ(GreedyAllocator().allocate(d), literalAlgorithm1(d)) << "instance " << k;
  }
}

TEST(GreedyAllocator, BreaksTiesInRowMajorOrder) {
  const Eigen::MatrixXd d = Eigen::MatrixXd::Constant(3, 3, 2.0);
  EXPECT_EQ(GreedyAllocator().allocate(d), (std::vector<RobotTask>{{0, 0}, {1, 1}, {2, 2}}));
}

TEST(GreedyAllocator, LeavesExtraRobotsIdleWhenTargetsAreFewer) {
  std::mt19937_64 rng(2);
  const Eigen::MatrixXd d = randomDistances(5, 2, rng);
  const auto tasks = GreedyAllocator().allocate(d);
  expectOneToOne(tasks, d);
}

TEST(GreedyAllocator, LeavesExtraTargetsForLaterRoundsWhenRobotsAreFewer) {
  std::mt19937_64 rng(3);
  const Eigen::MatrixXd d = randomDistances(2, 7, rng);
  const auto tasks = GreedyAllocator().allocate(d);
  expectOneToOne(tasks, d);
}

TEST(HungarianAllocator, FindsTheOptimalTotalDistance) {
  std::mt19937_64 rng(4);
  for (int k = 0; k < 200; ++k) {
    const int n = 1 + k % 5;
    const int m = 1 + (k * 3) % 6;
    const Eigen::MatrixXd d = randomDistances(n, m, rng);
    const auto tasks = HungarianAllocator().allocate(d);
    expectOneToOne(tasks, d);
    EXPECT_NEAR(totalDistance(d, tasks), bruteForceOptimum(d), 1e-9) << n << "x" << m << " instance " << k;
  }
}

TEST(HungarianAllocator, BeatsGreedyWhereGreedyIsMyopic) {
  Eigen::MatrixXd d(2, 2);
  d << 1.0, 2.0,
       3.0, 100.0;
  EXPECT_EQ(HungarianAllocator().allocate(d), (std::vector<RobotTask>{{0, 1}, {1, 0}}));
}

TEST(HungarianAllocator, IsNeverWorseThanGreedy) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) {
    const Eigen::MatrixXd d = randomDistances(2 + k % 20, 2 + (k * 7) % 60, rng);
    EXPECT_LE(totalDistance(d, HungarianAllocator().allocate(d)),
              totalDistance(d, GreedyAllocator().allocate(d)) + 1e-9);
  }
}

TEST(TaskAllocator, ReturnsNoPairsForAnEmptyMatrix) {
  EXPECT_TRUE(GreedyAllocator().allocate(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_TRUE(HungarianAllocator().allocate(Eigen::MatrixXd(2, 0)).empty());
}

TEST(TaskAllocator, IsChosenByName) {
  auto greedy = makeTaskAllocator("greedy");
  auto hungarian = makeTaskAllocator("hungarian");
  ASSERT_TRUE(greedy.ok());
  ASSERT_TRUE(hungarian.ok());
  EXPECT_EQ((*greedy)->name(), "greedy");
  EXPECT_EQ((*hungarian)->name(), "hungarian");
}

TEST(TaskAllocator, RefusesAnUnknownNameNamingTheArgument) {
  auto bad = makeTaskAllocator("auction");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("--allocator"), std::string::npos);
  EXPECT_NE(bad.error().message.find("auction"), std::string::npos);
}

}  // namespace
}  // namespace airground::mission
