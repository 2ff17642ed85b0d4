#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "airground/mission/gcs_node.h"
#include "airground/mission/in_process_bus.h"
#include "airground/mission/mission_report.h"
#include "airground/mission/mission_summary.h"
#include "airground/mission/scheduler.h"
#include "airground/mission/world_generator.h"
#include "process_temp_dir.h"

namespace airground::mission {
namespace {

RobotPose poseAt(const std::string& robot, double x, double y, double z, TimeNs t = 0) {
  RobotPose p;
  p.stamp_ns = t;
  p.robot = robot;
  p.position = {x, y, z};
  return p;
}

// A world with one obstacle and two markers, and a short scripted run of its robots.
class GcsTest : public ::testing::Test {
protected:
  GcsTest() {
    world = randomWorld(3);
    world.markers.resize(2);
    world.obstacles.clear();
    Obstacle box;
    box.shape = Obstacle::Shape::kBox;
    box.center = {2.0, 2.0};
    box.size = {0.4, 0.4};
    world.obstacles.push_back(box);
  }
  World world;
  InProcessBus bus;
};

TEST_F(GcsTest, ScoresEstimatesAgainstTheTruth) {
  GcsNode gcs(bus, world);
  TargetList list;
  const auto& m0 = world.markers[0];
  list.targets.push_back({m0.id, {m0.position.x() + 0.003, m0.position.y() - 0.004, 0.0}, 12});
  bus.publish(topics::targetList(), list);
  bus.deliverPending();
  const MissionSummary s = summarizeMission(gcs.record(), world, RunInfo{});
  EXPECT_EQ(s.markers_detected, 1);
  EXPECT_NEAR(s.targets[0].error_mm, 5.0, 1e-6);
  EXPECT_EQ(s.targets[0].observations, 12u);
  EXPECT_FALSE(s.targets[1].detected);
  EXPECT_FALSE(s.success);
}

// Table I: the markers without, then with, objects in their margin; detected and the mean
// error over the detected ones of each group; in summary.json and, in the paper's layout,
// in the report.
TEST_F(GcsTest, GroupsTheMarkersAsTableIByObjectsInTheirMargin) {
  world.markers.push_back(world.markers[0]);
  world.markers.back().id = world.markers[0].id == 40 ? 41 : 40;
  world.markers.back().position += Eigen::Vector2d(0.3, 0.0);
  world.markers[0].strokes = 0;
  world.markers[1].strokes = 2;
  world.markers[2].strokes = 0;
  GcsNode gcs(bus, world);
  TargetList list;
  const auto& m0 = world.markers[0];
  const auto& m1 = world.markers[1];
  list.targets.push_back({m0.id, {m0.position.x() + 0.003, m0.position.y() - 0.004, 0.0}, 12});  // 5 mm
  list.targets.push_back({m1.id, {m1.position.x(), m1.position.y() + 0.010, 0.0}, 7});           // 10 mm
  bus.publish(topics::targetList(), list);
  bus.deliverPending();
  const MissionSummary s = summarizeMission(gcs.record(), world, RunInfo{});
  ASSERT_EQ(s.table_i.size(), 2u);
  EXPECT_FALSE(s.table_i[0].objects_in_margin);
  EXPECT_EQ(s.table_i[0].detected, 1);
  EXPECT_EQ(s.table_i[0].total, 2);
  EXPECT_NEAR(s.table_i[0].mean_error_mm, 5.0, 1e-6);
  EXPECT_TRUE(s.table_i[1].objects_in_margin);
  EXPECT_EQ(s.table_i[1].detected, 1);
  EXPECT_EQ(s.table_i[1].total, 1);
  EXPECT_NEAR(s.table_i[1].mean_error_mm, 10.0, 1e-6);
  const auto json = nlohmann::json::parse(summaryJson(s, gcs.record()));
  ASSERT_EQ(json["table_i"].size(), 2u);
  EXPECT_EQ(json["table_i"][1]["objects_in_margin"], true);
  EXPECT_EQ(json["table_i"][1]["detected"], 1);
  EXPECT_EQ(json["targets"][1]["objects_in_margin"], true);

  const auto dir = airground::test::uniqueTempDir("gcs_table_i");
  // No trajectory to plot here: gnuplot may fail, the report is written all the same.
  (void)writeMissionReport(dir.string(), gcs.record(), world, s);
  ASSERT_TRUE(std::filesystem::exists(dir / "report.html"));
  std::ifstream html(dir / "report.html");
  std::stringstream text;
  text << html.rdbuf();
  EXPECT_NE(text.str().find("paper Table I"), std::string::npos);
  EXPECT_NE(text.str().find("<tr><td>No</td><td>1/2</td><td>5.0</td></tr>"), std::string::npos);
  EXPECT_NE(text.str().find("<tr><td>Yes</td><td>1/1</td><td>10.0</td></tr>"), std::string::npos);

  // A world whose markers are all of one kind has a one-row Table I and no such section.
  world.markers[1].strokes = 0;
  const MissionSummary one = summarizeMission(gcs.record(), world, RunInfo{});
  ASSERT_EQ(one.table_i.size(), 1u);
  EXPECT_EQ(one.table_i[0].total, 3);
}

TEST_F(GcsTest, CountsAFalseDetection) {
  GcsNode gcs(bus, world);
  TargetList list;
  list.targets.push_back({49, {1.0, 1.0, 0.0}, 1});
  if (world.markers[0].id == 49 || world.markers[1].id == 49) GTEST_SKIP();
  bus.publish(topics::targetList(), list);
  bus.deliverPending();
  EXPECT_EQ(summarizeMission(gcs.record(), world, RunInfo{}).false_targets, (std::vector<int>{49}));
}

TEST_F(GcsTest, CountsOneCollisionPerContactNotPerSample) {
  GcsNode gcs(bus, world);
  Scheduler scheduler(bus);
  scheduler.add(gcs);
  const std::string ugv = world.ugvs[0].name;
  scheduler.add({"truth", 50.0, [&](TimeNs t) {
                   const double s = toSeconds(t);  // drives into the box at x = 1.8 and stays
                   bus.publish(topics::truePose(ugv), poseAt(ugv, std::min(1.0 + 0.5 * s, 1.9), 2.0, 0.0, t));
                 }});
  scheduler.runUntil(4 * kNanosecondsPerSecond);
  const auto& collisions = gcs.record().collisions;
  ASSERT_EQ(collisions.size(), 1u);
  EXPECT_EQ(collisions[0].robot, ugv);
  EXPECT_EQ(collisions[0].with, "obstacles[0]");
  EXPECT_NEAR(gcs.record().distance_travelled.at(ugv), 0.9, 1e-9);
}

TEST_F(GcsTest, MeasuresTheUavTrackingErrorDuringTheCoverageOnly) {
  GcsNode gcs(bus, world);
  Scheduler scheduler(bus);
  scheduler.add(gcs);
  bus.publish(topics::missionPhase(), MissionPhase{0, Phase::kCoverage, ""});
  scheduler.add({"uav", 50.0, [&](TimeNs t) {
                   const bool covering = t < 2 * kNanosecondsPerSecond;
                   if (t == 2 * kNanosecondsPerSecond) bus.publish(topics::missionPhase(), MissionPhase{t, Phase::kToCentroid, ""});
                   bus.publish(topics::truePose(world.uav.name), poseAt(world.uav.name, 1.0, 1.0, covering ? 1.03 : 1.5, t));
                   bus.publish(topics::desiredPose(world.uav.name), poseAt(world.uav.name, 1.0, 1.0, 1.0, t));
                 }});
  scheduler.runUntil(3 * kNanosecondsPerSecond);
  RunInfo run;
  run.simulated_s = 3.0;
  const MissionSummary s = summarizeMission(gcs.record(), world, run);
  EXPECT_NEAR(s.coverage_rms_m, 0.03, 1e-9);
  ASSERT_EQ(s.phase_durations_s.size(), 2u);
  EXPECT_EQ(s.phase_durations_s[0].first, "coverage");
  EXPECT_NEAR(s.phase_durations_s[0].second, 2.0, 1e-9);
}

TEST_F(GcsTest, WritesSummaryLogsPlotsAndAReportThatNeedsNoNetwork) {
  GcsNode gcs(bus, world);
  Scheduler scheduler(bus);
  scheduler.add(gcs);
  scheduler.add({"truth", 50.0, [&](TimeNs t) {
                   const double s = toSeconds(t);
                   bus.publish(topics::truePose(world.uav.name), poseAt(world.uav.name, s, 1.0, 1.0, t));
                   bus.publish(topics::desiredPose(world.uav.name), poseAt(world.uav.name, s, 1.0, 1.0, t));
                   bus.publish(topics::truePose(world.ugvs[0].name), poseAt(world.ugvs[0].name, 0.5, 0.2 * s, 0.0, t));
                 }});
  scheduler.runUntil(2 * kNanosecondsPerSecond);
  const auto dir = airground::test::uniqueTempDir("gcs_report");
  RunInfo run;
  run.world = "random:3";
  run.simulated_s = 2.0;
  const MissionSummary summary = summarizeMission(gcs.record(), world, run);
  const Status written = writeMissionReport(dir.string(), gcs.record(), world, summary);
  ASSERT_TRUE(written.ok()) << written.error().message;
  for (const char* file : {"summary.json", "uav.csv", "ugvs.csv", "detections.csv", "assignments.csv", "events.csv",
                           "uav_commands.csv", "uav_xyz.png", "uav_xyz.svg", "top_view.png", "top_view.svg", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  std::ifstream html(dir / "report.html");
  std::stringstream text;
  text << html.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  EXPECT_EQ(text.str().find("http://cdn"), std::string::npos);
  EXPECT_EQ(text.str().find("https://"), std::string::npos);
  std::ifstream csv(dir / "uav.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,", 0), 0u);
}

TEST_F(GcsTest, KeepsSummaryAndLogsWhenThePlottingToolFails) {
  GcsNode gcs(bus, world);
  const auto dir = airground::test::uniqueTempDir("gcs_report_no_gnuplot");
  ReportParams params;
  params.gnuplot = "/nonexistent/gnuplot";
  const Status written = writeMissionReport(dir.string(), gcs.record(), world, summarizeMission(gcs.record(), world, {}), params);
  EXPECT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find("plots.gp"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "uav.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report.html"));
}

}  // namespace
}  // namespace airground::mission
