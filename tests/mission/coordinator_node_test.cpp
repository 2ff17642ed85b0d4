#include "airground/mission/coordinator_node.h"

#include <map>

#include <gtest/gtest.h>

#include "airground/mission/greedy_allocator.h"
#include "airground/mission/hungarian_allocator.h"
#include "airground/mission/in_process_bus.h"

namespace airground::mission {
namespace {

class CoordinatorTest : public ::testing::Test {
protected:
  void SetUp() override {
    for (const std::string ugv : {"ugv0", "ugv1"})
      bus.subscribe<Assignment>(topics::assignment(ugv), [this](const Assignment& a) { latest[a.robot] = a; });
  }
  void pose(const std::string& robot, double x, double y) {
    RobotPose p;
    p.robot = robot;
    p.position = {x, y, 0.0};
    bus.publish(topics::pose(robot), p);
  }
  void targets(std::vector<std::pair<int, Vector3>> list) {
    TargetList l;
    for (auto& [id, at] : list) l.targets.push_back({id, at, 3});
    bus.publish(topics::targetList(), l);
  }
  void phase(Phase p) { bus.publish(topics::missionPhase(), MissionPhase{0, p, ""}); }
  void reached(const std::string& robot, int target, TaskOutcome outcome = TaskOutcome::kReached) {
    bus.publish(topics::reached(), ReachedEvent{0, robot, target, outcome, {}});
  }

  InProcessBus bus;
  std::map<std::string, Assignment> latest;
};

TEST_F(CoordinatorTest, AssignsNothingBeforeTheReachingPhase) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  pose("ugv0", 0, 0);
  targets({{4, {1, 0, 0}}});
  phase(Phase::kCoverage);
  bus.deliverPending();
  EXPECT_TRUE(latest.empty());
  EXPECT_EQ(coordinator.rounds(), 0u);
}

TEST_F(CoordinatorTest, GivesEachRobotItsNearestTargetWhenReachingStarts) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  pose("ugv0", 0, 0);
  pose("ugv1", 0, 3);
  targets({{4, {1, 3, 0}}, {9, {1, 0, 0}}, {2, {3, 1.5, 0}}});
  phase(Phase::kReaching);
  bus.deliverPending();
  ASSERT_EQ(latest.size(), 2u);
  EXPECT_EQ(latest["ugv0"].target_id, 9);
  EXPECT_EQ(latest["ugv1"].target_id, 4);
  EXPECT_DOUBLE_EQ(latest["ugv1"].goal.y, 3.0);
  EXPECT_EQ(latest["ugv0"].round, 1u);
}

TEST_F(CoordinatorTest, GivesTheRemainingTargetToTheRobotThatFinishes) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  pose("ugv0", 0, 0);
  pose("ugv1", 0, 3);
  targets({{4, {1, 3, 0}}, {9, {1, 0, 0}}, {2, {3, 1.5, 0}}});
  phase(Phase::kReaching);
  bus.deliverPending();
  pose("ugv0", 1, 0);  // ugv0 drove to target 9 and reached it
  reached("ugv0", 9);
  bus.deliverPending();
  EXPECT_EQ(coordinator.rounds(), 2u);
  EXPECT_EQ(latest["ugv1"].target_id, 4);
  EXPECT_EQ(latest["ugv0"].target_id, 2);
  EXPECT_EQ(latest["ugv0"].round, 2u);
}

TEST_F(CoordinatorTest, StopsEveryRobotWhenAllTargetsAreDone) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  pose("ugv0", 0, 0);
  pose("ugv1", 0, 3);
  targets({{4, {1, 3, 0}}, {9, {1, 0, 0}}});
  phase(Phase::kReaching);
  reached("ugv0", 9);
  reached("ugv1", 4, TaskOutcome::kGaveUp);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv0"].target_id, -1);
  EXPECT_EQ(latest["ugv1"].target_id, -1);
  EXPECT_EQ(coordinator.reachedTargets(), (std::set<int>{9}));
  EXPECT_EQ(coordinator.abandonedTargets(), (std::set<int>{4}));
}

TEST_F(CoordinatorTest, IgnoresARepeatedReachedEvent) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  pose("ugv0", 0, 0);
  pose("ugv1", 0, 3);
  targets({{4, {1, 3, 0}}, {9, {1, 0, 0}}});
  phase(Phase::kReaching);
  reached("ugv0", 9);
  reached("ugv0", 9);
  bus.deliverPending();
  EXPECT_EQ(coordinator.rounds(), 2u);
}

TEST_F(CoordinatorTest, LeavesTheExtraRobotIdleWhenTargetsAreFewer) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<HungarianAllocator>());
  pose("ugv0", 0, 0);
  pose("ugv1", 0, 3);
  targets({{4, {1, 2.5, 0}}});
  phase(Phase::kReaching);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv0"].target_id, -1);
  EXPECT_EQ(latest["ugv1"].target_id, 4);
}

TEST_F(CoordinatorTest, RepublishesTheCurrentRoundPeriodically) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  pose("ugv0", 0, 0);
  pose("ugv1", 0, 3);
  targets({{4, {1, 3, 0}}});
  phase(Phase::kReaching);
  bus.deliverPending();
  latest.clear();
  coordinator.tasks().front().step(5 * kNanosecondsPerSecond);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv1"].target_id, 4);
  EXPECT_EQ(latest["ugv1"].round, 1u);
  EXPECT_EQ(latest["ugv1"].stamp_ns, 5 * kNanosecondsPerSecond);
}

}  // namespace
}  // namespace airground::mission
