#include "airground/mission/mission_runner.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "airground/mission/mission_report.h"
#include "airground/mission/twin_camera.h"
#include "airground/mission/world_generator.h"
#include "process_temp_dir.h"
#include "airground/mission/world_file.h"
#include "default_world.h"

namespace airground::mission {
namespace {

using airground::mission::test::defaultWorld;

std::string summaryWithoutTiming(const MissionResult& r) {
  std::string json = summaryJson(r.summary, r.record);
  return json.substr(0, json.find("\"timing\""));  // the wall clock is the only varying part
}

MissionResult run(const World& world, const std::string& allocator = "greedy", unsigned search_threads = 2) {
  auto camera = makeTwinCamera(world);
  EXPECT_TRUE(camera.ok());
  MissionOptions options;
  options.allocator = allocator;
  options.search_threads = search_threads;
  auto result = runMission(world, options, std::move(*camera));
  EXPECT_TRUE(result.ok()) << result.error().message;
  return std::move(*result);
}

// The reference experiment against issue 5's acceptance figures, in one test: ctest runs
// each test in its own process, and one mission costs about 25 s of one core.
TEST(MissionRunner, MeetsTheAcceptanceFiguresOnTheDefaultWorld) {
  const MissionResult r = run(defaultWorld());
  const MissionSummary& s = r.summary;
  EXPECT_EQ(s.markers_detected, 5);
  EXPECT_TRUE(s.false_targets.empty());
  EXPECT_LE(s.mean_error_mm, 20.0);
  EXPECT_EQ(s.targets_reached, 5);
  EXPECT_TRUE(s.collisions.empty());
  EXPECT_LT(s.coverage_rms_m, 0.05);
  EXPECT_EQ(s.run.end_reason, "all targets reached");
  EXPECT_TRUE(s.success);
  ASSERT_FALSE(r.record.uav.empty());
  EXPECT_LT(r.record.uav.back().position.z(), 0.05);  // landed
}

TEST(MissionRunner, GivesTheSameSummaryForTheSameSeed) {
  World world = defaultWorld();
  world.mission.time_limit = 30.0;  // take-off and a third of the coverage, camera included
  const MissionResult a = run(world);
  EXPECT_GT(a.record.observations.size(), 0u);
  EXPECT_EQ(summaryWithoutTiming(a), summaryWithoutTiming(run(world)));
}

// Issue 14: the UAV's perception on a thread of its own changes nothing but the timing —
// the whole mission, reaching included, where the end-of-tasks check reads the sightings.
TEST(MissionRunner, GivesTheSameSummaryWhateverTheSearchThreads) {
  // Two threads each with a locator of its own, one, and none (on the simulation's thread):
  // the same latency, the same run.
  const MissionResult threaded = run(defaultWorld(), "greedy", 2);
  const MissionResult inline_ = run(defaultWorld(), "greedy", 0);
  const MissionResult one = run(defaultWorld(), "greedy", 1);
  EXPECT_TRUE(threaded.summary.success);
  EXPECT_EQ(summaryWithoutTiming(one), summaryWithoutTiming(inline_));
  EXPECT_GT(threaded.record.observations.size(), 100u);
  EXPECT_EQ(summaryWithoutTiming(threaded), summaryWithoutTiming(inline_));
  ASSERT_EQ(threaded.record.observations.size(), inline_.record.observations.size());
  for (std::size_t k = 0; k < threaded.record.observations.size(); ++k) {
    const TargetObservation &a = threaded.record.observations[k], &b = inline_.record.observations[k];
    EXPECT_EQ(a.stamp_ns, b.stamp_ns);
    EXPECT_EQ(a.marker_id, b.marker_id);
    EXPECT_EQ(a.position.x, b.position.x);
    EXPECT_EQ(a.position.y, b.position.y);
  }
}

std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(MissionRunner, GivesTheSameRecordForTheSameSeedThroughAllocationAndReaching) {
  // A small random world run to its end twice: allocation, re-allocation when a robot
  // reaches its target, parking and landing all happen, where map order and ties matter.
  RandomWorldParams small;
  small.min_side = small.max_side = 3.0;
  small.min_ugvs = small.max_ugvs = 2;
  small.min_markers = small.max_markers = 3;
  small.min_obstacles = small.max_obstacles = 2;
  const World world = randomWorld(4, small);
  const MissionResult a = run(world);
  const MissionResult b = run(world);
  ASSERT_TRUE(a.summary.success) << a.summary.run.end_reason;
  EXPECT_EQ(a.summary.targets_reached, 3);
  const std::filesystem::path dir = airground::test::processTempDir();
  ReportParams no_plots;
  no_plots.plots = false;
  ASSERT_TRUE(writeMissionReport((dir / "a").string(), a.record, world, a.summary, no_plots).ok());
  ASSERT_TRUE(writeMissionReport((dir / "b").string(), b.record, world, b.summary, no_plots).ok());
  nlohmann::json sa = nlohmann::json::parse(fileText(dir / "a" / "summary.json"));
  nlohmann::json sb = nlohmann::json::parse(fileText(dir / "b" / "summary.json"));
  sa.erase("timing");  // the wall clock is the only part that may differ
  sb.erase("timing");
  EXPECT_EQ(sa, sb);
  for (const auto& entry : std::filesystem::directory_iterator(dir / "a")) {
    if (entry.path().extension() != ".csv") continue;
    const std::filesystem::path twin = dir / "b" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(twin)) << twin;
    EXPECT_EQ(fileText(entry.path()), fileText(twin)) << entry.path().filename();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "assignments.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "events.csv"));
}

TEST(MissionRunner, StopsAtTheTimeLimitWithThatReason) {
  World world = defaultWorld();
  world.mission.time_limit = 5.0;
  const MissionResult r = run(world);
  EXPECT_EQ(r.summary.run.end_reason, "time limit 5 s (in phase coverage, 0 targets found, 0 reached)");
  EXPECT_FALSE(r.summary.success);
  EXPECT_NEAR(r.summary.run.simulated_s, 5.0, 1e-9);
}

TEST(MissionRunner, AnInterruptEndsTheRunWhereItIsAndKeepsTheRecord) {
  std::atomic<bool> interrupt{false};
  MissionOptions options;
  options.interrupt = &interrupt;
  options.progress = [&](const MissionProgress& p) {
    if (p.simulated_s >= 6.0) interrupt = true;  // as Ctrl-C would, during the coverage
  };
  const World world = defaultWorld();
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok());
  auto result = runMission(world, options, std::move(*camera));
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->summary.run.end_reason.rfind("interrupted (in phase coverage", 0), 0u)
      << result->summary.run.end_reason;
  EXPECT_FALSE(result->summary.success);
  EXPECT_NEAR(result->summary.run.simulated_s, 6.0, 1.0 + 1e-9);  // within one progress period
  EXPECT_FALSE(result->record.uav.empty());
}

TEST(MissionRunner, TheWallClockLimitEndsTheRunWithThatReasonAndKeepsTheRecord) {
  MissionOptions options;
  options.wall_limit_s = 1e-9;  // passed by the first step, however fast the machine
  const World world = defaultWorld();
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok());
  auto result = runMission(world, options, std::move(*camera));
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->summary.run.end_reason.rfind("wall-clock limit 0 s (in phase ", 0), 0u) << result->summary.run.end_reason;
  EXPECT_FALSE(result->summary.success);
  EXPECT_LT(result->summary.run.simulated_s, 1.0);
}

TEST(MissionReport, RefusesAnOutputFolderThatIsAFileBeforeTheRun) {
  const std::filesystem::path file = airground::test::processTempDir() / "a_file";
  std::ofstream(file) << "x";
  const Status s = prepareReportFolder(file.string());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message.rfind("--out " + file.string() + ": ", 0), 0u) << s.error().message;
  EXPECT_TRUE(prepareReportFolder((airground::test::processTempDir() / "new" / "folder").string()).ok());
}

// The paper's Table I compares its detector with the classic one: the twin runs either
// baseline on the same world, and the summary says which ran (issue 17). Both read every
// marker whose margin is clear; a dark curve touching the border (paper Fig. 6) hides a
// marker from them in frames where the robust detector reads it (MeetsTheAcceptance...).
TEST(MissionRunner, RunsWithEachBaselineDetectorAndSaysWhichInTheSummary) {
  const std::pair<const char*, const char*> baselines[] = {{"opencv", "DICT_4X4_50"}, {"apriltag", "DICT_APRILTAG_36h11"}};
  for (const auto& [detector, dictionary] : baselines) {
    World world = defaultWorld();
    world.marker_dictionary = dictionary;
    world.mission.detector = detector;
    const MissionResult r = run(world);
    ASSERT_EQ(r.summary.table_i.size(), 2u) << detector;
    const MarginGroup& clear = r.summary.table_i[0];
    const MarginGroup& stroked = r.summary.table_i[1];
    EXPECT_EQ(clear.detected, clear.total) << detector;
    EXPECT_LT(stroked.detected, stroked.total) << detector;
    EXPECT_TRUE(r.summary.false_targets.empty()) << detector;
    EXPECT_EQ(nlohmann::json::parse(summaryJson(r.summary, r.record))["detector"], detector);
  }
}

// Every error source at size 0 is the same mission as none at all (issue 17).
TEST(MissionRunner, ErrorSourcesOfSizeZeroChangeNothing) {
  World world = defaultWorld();
  world.mission.time_limit = 30.0;
  const MissionResult plain = run(world);
  ErrorSources& e = world.error_sources;
  e.intrinsics_focal = e.intrinsics_principal_point_px = e.extrinsics_rotation_deg = e.extrinsics_translation_m = 0.0;
  e.time_offset_s = e.time_jitter_s = e.print_scale = e.lighting_gradient = e.vignetting = 0.0;
  e.rolling_shutter_s = e.marker_tilt_deg = 0.0;
  EXPECT_EQ(summaryWithoutTiming(run(world)), summaryWithoutTiming(plain));
}

// Every source at once, as the paper-hardware world sets them (clock jitter, JPEG and print
// scale included), over the first 30 s: the run goes through and the estimates get worse.
TEST(MissionRunner, EveryErrorSourceAtOnceRunsAndWorsensTheEstimates) {
  World world = defaultWorld();
  world.mission.time_limit = 30.0;
  const MissionSummary plain = run(world).summary;
  auto hardware = loadWorldFile(std::string(AIRGROUND_WORLDS_DIR) + "/paper_hardware.yaml");
  ASSERT_TRUE(hardware.ok()) << hardware.error().message;
  world.error_sources = hardware->error_sources;
  const MissionSummary worse = run(world).summary;
  ASSERT_GT(plain.markers_detected, 0);
  ASSERT_GT(worse.markers_detected, 0);
  EXPECT_GT(worse.mean_error_mm, plain.mean_error_mm + 5.0);
}

// Each source alone gives an estimate error that grows with its size (issue 17): the
// intrinsics' focal error (the paper's suspect) and the camera clock's offset, on three
// sizes, over the first 70 s (the markers the coverage has found by then).
TEST(MissionRunner, TheEstimateErrorGrowsWithTheFocalErrorAndTheTimeOffset) {
  World world = defaultWorld();
  world.mission.time_limit = 70.0;
  const double baseline = run(world).summary.mean_error_mm;
  const std::vector<std::pair<const char*, double ErrorSources::*>> sources = {
      {"intrinsics.focal", &ErrorSources::intrinsics_focal}, {"time_offset", &ErrorSources::time_offset_s}};
  const std::vector<std::vector<double>> sizes = {{0.01, 0.02, 0.04}, {0.02, 0.05, 0.1}};
  for (std::size_t k = 0; k < sources.size(); ++k) {
    double previous = baseline;
    for (const double size : sizes[k]) {
      World w = world;
      w.error_sources.*(sources[k].second) = size;
      const MissionSummary s = run(w).summary;
      EXPECT_GE(s.markers_detected, 2) << sources[k].first << " " << size;
      EXPECT_GT(s.mean_error_mm, previous) << sources[k].first << " " << size;
      previous = s.mean_error_mm;
    }
  }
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
