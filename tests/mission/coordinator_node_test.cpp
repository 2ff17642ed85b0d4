#include "airground/mission/coordinator_node.h"

#include <algorithm>
#include <map>
#include <vector>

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

// A restarted coordinator: the phase and the targets (transient local) come before any
// robot's pose; each robot joins the allocation when its first pose arrives.
TEST_F(CoordinatorTest, AllocatesAgainWhenARobotsFirstPoseComesDuringTheReachingPhase) {
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  targets({{4, {1, 3, 0}}, {9, {1, 0, 0}}});
  phase(Phase::kReaching);
  bus.deliverPending();
  ASSERT_EQ(latest.size(), 2u);
  EXPECT_EQ(latest["ugv0"].target_id, -1);  // nobody known yet: no task
  pose("ugv0", 0, 0);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv0"].target_id, 9);
  pose("ugv1", 0, 3);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv1"].target_id, 4);
  EXPECT_EQ(latest["ugv0"].target_id, 9);
  const auto rounds = coordinator.rounds();
  pose("ugv1", 0.1, 3);  // a later pose is no new round
  bus.deliverPending();
  EXPECT_EQ(coordinator.rounds(), rounds);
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
  reached("ugv0", 4, TaskOutcome::kGaveUp);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv0"].target_id, -1);
  EXPECT_EQ(latest["ugv1"].target_id, -1);
  EXPECT_EQ(coordinator.reachedTargets(), (std::set<int>{9}));
  EXPECT_EQ(coordinator.abandonedTargets(), (std::set<int>{4}));
}

TEST_F(CoordinatorTest, GivesATargetOneRobotGaveUpToAnotherAndAbandonsItWhenAllHave) {
  std::vector<ReachedEvent> abandoned;
  bus.subscribe<ReachedEvent>(topics::reached(), [&](const ReachedEvent& e) {
    if (e.outcome == TaskOutcome::kAbandoned) abandoned.push_back(e);
  });
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>());
  pose("ugv0", 0, 0);
  pose("ugv1", 0, 3);
  targets({{4, {1, 3, 0}}, {9, {1, 0, 0}}});
  phase(Phase::kReaching);
  reached("ugv0", 9, TaskOutcome::kGaveUp);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv0"].target_id, -1);  // not 9 again
  EXPECT_EQ(latest["ugv1"].target_id, 4);
  EXPECT_TRUE(coordinator.abandonedTargets().empty());
  reached("ugv1", 4);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv1"].target_id, 9);  // the other robot tries it
  reached("ugv1", 9, TaskOutcome::kGaveUp);
  bus.deliverPending();
  EXPECT_EQ(coordinator.abandonedTargets(), (std::set<int>{9}));
  ASSERT_EQ(abandoned.size(), 1u);
  EXPECT_EQ(abandoned[0].target_id, 9);
  EXPECT_EQ(latest["ugv1"].target_id, -1);
}

TEST_F(CoordinatorTest, ParksAnIdleRobotThatStandsNearAnOpenTargetInsideTheArea) {
  const Polygon area = {{0, -1}, {3, -1}, {3, 1}, {0, 1}};
  CoordinatorParams params;
  CoordinatorNode coordinator(bus, {"ugv0", "ugv1"}, std::make_unique<GreedyAllocator>(), area, params);
  pose("ugv0", 0.2, 0);
  pose("ugv1", 1.4, 0.3);
  targets({{9, {1, 0, 0}}, {4, {1.4, 0, 0}}});
  phase(Phase::kReaching);
  bus.deliverPending();
  pose("ugv0", 1, 0);  // ugv0 reached 9, 0.4 m from target 4, which ugv1 is nearer to
  reached("ugv0", 9);
  bus.deliverPending();
  EXPECT_EQ(latest["ugv1"].target_id, 4);
  const Assignment& a = latest["ugv0"];
  EXPECT_EQ(a.target_id, -1);
  ASSERT_TRUE(a.park);
  const Eigen::Vector2d spot(a.goal.x, a.goal.y);
  EXPECT_GE((spot - Eigen::Vector2d(1.4, 0)).norm(), params.park_clearance);
  EXPECT_TRUE(contains(area, spot));
  EXPECT_GE(std::min({spot.x(), 3 - spot.x(), spot.y() + 1, 1 - spot.y()}), params.park_border_margin);
  EXPECT_LE((spot - Eigen::Vector2d(1, 0)).norm(), 1.0);  // a near spot, not across the area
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
  EXPECT_FALSE(latest["ugv0"].park);  // 2.7 m from the target: in nobody's way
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
