#include "airground/mission/mission_runner.h"

#include <gtest/gtest.h>

#include "airground/mission/twin_camera.h"
#include "airground/mission/world_file.h"

namespace airground::mission {
namespace {

World defaultWorld() {
  auto world = loadWorldFile(std::string(AIRGROUND_WORLDS_DIR) + "/default.yaml");
  EXPECT_TRUE(world.ok()) << world.error().message;
  return *world;
}

std::string summaryWithoutTiming(const MissionResult& r) {
  std::string json = summaryJson(r.summary, r.record);
  return json.substr(0, json.find("\"timing\""));  // the wall clock is the only varying part
}

MissionResult run(const World& world, const std::string& allocator = "greedy") {
  auto camera = makeTwinCamera(world);
  EXPECT_TRUE(camera.ok());
  MissionOptions options;
  options.allocator = allocator;
  auto result = runMission(world, options, std::move(*camera));
  EXPECT_TRUE(result.ok()) << result.error().message;
  return std::move(*result);
}

// The reference experiment, run once for the whole suite (about 40 s of one core).
class DefaultMission : public ::testing::Test {
protected:
  static void SetUpTestSuite() { result_ = new MissionResult(run(defaultWorld())); }
  static void TearDownTestSuite() { delete result_; }
  static const MissionSummary& summary() { return result_->summary; }
  static MissionResult* result_;
};
MissionResult* DefaultMission::result_ = nullptr;

TEST_F(DefaultMission, FindsEveryMarker) {
  EXPECT_EQ(summary().markers_detected, 5);
  EXPECT_TRUE(summary().false_targets.empty());
}

TEST_F(DefaultMission, EstimatesTheMarkersWithinTwentyMillimetresOnAverage) {
  EXPECT_LE(summary().mean_error_mm, 20.0);
}

TEST_F(DefaultMission, ReachesEveryTargetWithoutCollision) {
  EXPECT_EQ(summary().targets_reached, 5);
  EXPECT_TRUE(summary().collisions.empty());
  EXPECT_EQ(summary().run.end_reason, "all targets reached");
  EXPECT_TRUE(summary().success);
}

TEST_F(DefaultMission, TracksTheCoverageWithinFiveCentimetres) { EXPECT_LT(summary().coverage_rms_m, 0.05); }

TEST_F(DefaultMission, LandsTheUavAtTheEnd) {
  ASSERT_FALSE(result_->record.uav.empty());
  EXPECT_LT(result_->record.uav.back().position.z(), 0.05);
}

TEST(MissionRunner, GivesTheSameSummaryForTheSameSeed) {
  World world = defaultWorld();
  world.mission.time_limit = 30.0;  // take-off and a third of the coverage, camera included
  const MissionResult a = run(world);
  EXPECT_GT(a.record.observations.size(), 0u);
  EXPECT_EQ(summaryWithoutTiming(a), summaryWithoutTiming(run(world)));
}

TEST(MissionRunner, StopsAtTheTimeLimitWithThatReason) {
  World world = defaultWorld();
  world.mission.time_limit = 5.0;
  const MissionResult r = run(world);
  EXPECT_EQ(r.summary.run.end_reason, "time limit 5 s");
  EXPECT_FALSE(r.summary.success);
  EXPECT_NEAR(r.summary.run.simulated_s, 5.0, 1e-9);
}

TEST(MissionRunner, RefusesAnUnknownPlannerNamingTheOption) {
  MissionOptions options;
  options.planner = "astar";
  auto result = runMission(defaultWorld(), options, TwinCamera{});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("--planner"), std::string::npos);
}

}  // namespace
}  // namespace airground::mission
