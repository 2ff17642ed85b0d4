// The UAV's mission phases (paper section III) as a state machine, transition by transition.

#include <gtest/gtest.h>

#include "airground/mission/uav_state_machine.h"

namespace airground::mission {
namespace {

UavSituation flying(bool trajectory_done = false) {
  UavSituation s;
  s.trajectory_done = trajectory_done;
  s.centroid_known = true;
  return s;
}

/// Takes a machine through take-off and coverage to the flight over the centroid.
UavStateMachine atToCentroid() {
  UavStateMachine m;
  m.step(flying());
  m.step(flying(true));
  m.step(flying(true));
  EXPECT_EQ(m.phase(), Phase::kToCentroid);
  return m;
}

TEST(UavStateMachine, FliesThePapersPhasesInOrder) {
  UavStateMachine m;
  EXPECT_EQ(m.phase(), Phase::kIdle);
  auto t = m.step(flying());
  ASSERT_TRUE(t);
  EXPECT_EQ(t->phase, Phase::kTakeOff);
  EXPECT_EQ(t->action, UavAction::kClimb);
  EXPECT_FALSE(m.step(flying(false))) << "climbing until the trajectory is done";
  t = m.step(flying(true));
  ASSERT_TRUE(t);
  EXPECT_EQ(t->action, UavAction::kFlyCoverage);
  EXPECT_FALSE(m.step(flying(false)));
  t = m.step(flying(true));
  ASSERT_TRUE(t);
  EXPECT_EQ(t->phase, Phase::kToCentroid);
  EXPECT_EQ(t->action, UavAction::kFlyToCentroid);
  UavSituation s = flying(true);
  s.targets = 3;
  t = m.step(s);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->phase, Phase::kReaching);
  EXPECT_EQ(t->action, UavAction::kTrackCentroid);
  s.trajectory_done = false;
  EXPECT_FALSE(m.step(s)) << "reaching until every task ended";
  s.all_tasks_ended = true;
  t = m.step(s);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->phase, Phase::kLanding);
  EXPECT_EQ(t->action, UavAction::kLandFromDesired);
  EXPECT_FALSE(m.step(s)) << "descending until landed";
  s.landed = true;
  t = m.step(s);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->phase, Phase::kDone);
  EXPECT_EQ(t->action, UavAction::kStopMotors);
  EXPECT_EQ(t->outcome, MissionOutcome::kAllTargetsReached);
  EXPECT_EQ(m.reason(), "all targets reached");
  EXPECT_FALSE(m.step(s)) << "done is final";
}

TEST(UavStateMachine, LandsWhereItIsWhenNothingWasFound) {
  UavStateMachine m = atToCentroid();
  auto t = m.step(flying(true));  // targets = 0
  ASSERT_TRUE(t);
  EXPECT_EQ(t->phase, Phase::kLanding);
  EXPECT_EQ(t->action, UavAction::kLandHere);
  UavSituation s = flying(true);
  s.landed = true;
  t = m.step(s);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->outcome, MissionOutcome::kNoTargetsFound);
  EXPECT_EQ(t->reason, "no targets found");
}

TEST(UavStateMachine, SaysHowManyTargetsWereGivenUp) {
  UavStateMachine m = atToCentroid();
  UavSituation s = flying(true);
  s.targets = 5;
  m.step(s);
  s.all_tasks_ended = true;
  m.step(s);
  s.landed = true;
  s.given_up = 2;
  const auto t = m.step(s);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->outcome, MissionOutcome::kTargetsGivenUp);
  EXPECT_EQ(t->reason, "2 of 5 targets given up");
}

TEST(UavStateMachine, EndsWhenNoGroundRobotWasHeardAfterTheCoverage) {
  UavStateMachine m;
  m.step(flying());
  m.step(flying(true));
  UavSituation s = flying(true);
  s.centroid_known = false;
  const auto t = m.step(s);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->phase, Phase::kDone);
  EXPECT_EQ(t->action, UavAction::kNone);
  EXPECT_EQ(t->outcome, MissionOutcome::kFailed);
  EXPECT_EQ(m.reason(), "no ground robot heard from");
}

TEST(UavStateMachine, AnEndIsFinalAndTheFirstOneCounts) {
  UavStateMachine m;
  m.step(flying());
  const auto t = m.end(MissionOutcome::kTimeLimit, "time limit 600 s (in phase take_off)");
  ASSERT_TRUE(t);
  EXPECT_EQ(m.phase(), Phase::kDone);
  EXPECT_FALSE(m.end(MissionOutcome::kInterrupted, "interrupted"));
  EXPECT_EQ(m.outcome(), MissionOutcome::kTimeLimit);
  EXPECT_FALSE(m.step(flying(true)));
  EXPECT_STREQ(missionOutcomeName(m.outcome()), "time_limit");
}

}  // namespace
}  // namespace airground::mission
