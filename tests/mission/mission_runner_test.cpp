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

TEST(MissionRunner, GivesTheSameSummaryForTheSameSeed) {
  const World world = defaultWorld();
  EXPECT_EQ(summaryWithoutTiming(run(world)), summaryWithoutTiming(run(world)));
}

TEST(MissionRunner, EndsWithAReasonAndLandsTheUav) {
  const MissionResult r = run(defaultWorld());
  EXPECT_FALSE(r.summary.run.end_reason.empty());
  ASSERT_FALSE(r.record.uav.empty());
  EXPECT_LT(r.record.uav.back().position.z(), 0.05);
  EXPECT_LT(r.summary.run.simulated_s, defaultWorld().mission.time_limit);
}

TEST(MissionRunner, StopsAtTheTimeLimitWithThatReason) {
  World world = defaultWorld();
  world.mission.time_limit = 20.0;
  const MissionResult r = run(world);
  EXPECT_EQ(r.summary.run.end_reason, "time limit 20 s");
  EXPECT_FALSE(r.summary.success);
  EXPECT_NEAR(r.summary.run.simulated_s, 20.0, 1e-9);
}

TEST(MissionRunner, RefusesAnUnknownPlannerNamingTheOption) {
  MissionOptions options;
  options.planner = "astar";
  auto result = runMission(defaultWorld(), options, TwinCamera{});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("--planner"), std::string::npos);
}

TEST(MissionRunner, TracksTheCoverageWithinFiveCentimetres) {
  EXPECT_LT(run(defaultWorld()).summary.coverage_rms_m, 0.05);
}

}  // namespace
}  // namespace airground::mission
