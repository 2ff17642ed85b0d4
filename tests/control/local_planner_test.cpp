#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "airground/control/evaluation/planner_episode.h"
#include "airground/control/evaluation/planner_scenes.h"
#include "airground/control/ground/scan_simulator.h"
#include "airground/control/planners/dwa_planner.h"
#include "airground/control/planners/gd_dwa_planner.h"

namespace airground::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::unique_ptr<LocalPlanner>> planners() {
  std::vector<std::unique_ptr<LocalPlanner>> out;
  out.push_back(std::make_unique<DwaPlanner>(*DwaPlanner::create()));
  out.push_back(std::make_unique<GdDwaPlanner>(*GdDwaPlanner::create()));
  return out;
}

LidarScan scanOf(const ObstacleField& field, const Pose2D& pose = {}) {
  return ScanSimulator::create()->simulate(pose, field);
}

bool isStop(const PlanResult& r) { return r.command.linear == 0.0 && r.command.angular == 0.0; }

TEST(LocalPlanner, StopsWithAnErrorOnAnEmptyScan) {
  for (const auto& planner : planners()) {
    LidarScan empty;
    const PlanResult r = planner->computeVelocity({Pose2D{}, {0.2, 0.0}, {3.0, 0.0}, &empty});
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput) << planner->name();
    EXPECT_TRUE(isStop(r));
    EXPECT_NE(r.reason.find("scan.ranges"), std::string::npos);
  }
}

TEST(LocalPlanner, StopsWithAnErrorOnNonFiniteState) {
  const LidarScan scan = scanOf({});
  for (const auto& planner : planners()) {
    Pose2D bad;
    bad.position.x() = kNaN;
    PlanResult r = planner->computeVelocity({bad, {}, {3.0, 0.0}, &scan});
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
    EXPECT_TRUE(isStop(r));
    r = planner->computeVelocity({Pose2D{}, {kNaN, 0.0}, {3.0, 0.0}, &scan});
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
    r = planner->computeVelocity({Pose2D{}, {}, {kNaN, 0.0}, &scan});
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
    r = planner->computeVelocity({Pose2D{}, {}, {3.0, 0.0}, nullptr});
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  }
}

TEST(LocalPlanner, NeverCommandsNaNForScansFullOfInvalidReturns) {
  LidarScan scan;
  scan.ranges.assign(360, kNaN);
  for (int i = 0; i < 360; i += 3) scan.ranges[i] = 0.0;  // below range_min: invalid too
  for (const auto& planner : planners()) {
    const PlanResult r = planner->computeVelocity({Pose2D{}, {0.1, 0.3}, {3.0, 1.0}, &scan});
    EXPECT_TRUE(std::isfinite(r.command.linear) && std::isfinite(r.command.angular)) << planner->name();
    EXPECT_EQ(r.status, PlanStatus::kMoving);
  }
}

TEST(LocalPlanner, StopsAtTheGoal) {
  const LidarScan scan = scanOf({});
  for (const auto& planner : planners()) {
    const PlanResult r = planner->computeVelocity({Pose2D{}, {0.2, 0.0}, {0.05, 0.0}, &scan});
    EXPECT_EQ(r.status, PlanStatus::kGoalReached);
    EXPECT_TRUE(isStop(r));
  }
}

TEST(LocalPlanner, DrivesAtFullSpeedTowardAFreeGoalAhead) {
  const LidarScan scan = scanOf({});
  for (const auto& planner : planners()) {
    const PlanResult r = planner->computeVelocity({Pose2D{}, {0.22, 0.0}, {3.0, 0.0}, &scan});
    EXPECT_EQ(r.status, PlanStatus::kMoving);
    EXPECT_NEAR(r.command.linear, 0.22, 0.03) << planner->name();
    EXPECT_NEAR(r.command.angular, 0.0, 0.05) << planner->name();
  }
}

TEST(LocalPlanner, TurnsTowardAGoalOnTheLeft) {
  const LidarScan scan = scanOf({});
  for (const auto& planner : planners()) {
    const PlanResult r = planner->computeVelocity({Pose2D{}, {0.1, 0.0}, {0.0, 3.0}, &scan});
    EXPECT_GT(r.command.angular, 0.0) << planner->name();
  }
}

TEST(LocalPlanner, CommandsStayInsideTheDynamicWindow) {
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(0.6, 0.05), 0.2});
  const LidarScan scan = scanOf(field);
  for (const auto& planner : planners()) {
    const VelocityCommand now{0.15, -0.5};
    const PlanResult r = planner->computeVelocity({Pose2D{}, now, {3.0, 0.0}, &scan});
    const DynamicWindow w(planner->windowParams(), now, scan);
    EXPECT_GE(r.command.linear, w.window().v_min - 1e-12);
    EXPECT_LE(r.command.linear, w.window().v_max + 1e-12);
    EXPECT_GE(r.command.angular, w.window().w_min - 1e-12);
    EXPECT_LE(r.command.angular, w.window().w_max + 1e-12);
    EXPECT_TRUE(w.isAdmissible(r.command.linear, w.freeLength(r.command.linear, r.command.angular)));
  }
}

TEST(LocalPlanner, RejectsInvalidParameters) {
  DynamicWindowParams w;
  w.max_linear_speed = -0.2;
  EXPECT_FALSE(DwaPlanner::create(w).ok());
  EXPECT_FALSE(GdDwaPlanner::create(w).ok());
  DwaParams d;
  d.heading_weight = kNaN;
  EXPECT_FALSE(DwaPlanner::create({}, d).ok());
  GdDwaParams g;
  g.max_iterations = 0;
  auto r = GdDwaPlanner::create({}, g);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("gd_dwa.max_iterations"), std::string::npos);
}

TEST(GdDwaPlanner, SafeDirectionIsTheGoalBearingWhenFree) {
  const GdDwaPlanner planner = *GdDwaPlanner::create();
  const DynamicWindow w(planner.windowParams(), {}, scanOf({}));
  EXPECT_NEAR(planner.safeDirection(w, {1.0, 1.0}), M_PI / 4, 1e-12);
}

TEST(GdDwaPlanner, SafeDirectionAvoidsAnObstacleOnTheGoalBearing) {
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(0.8, 0.0), 0.2});
  const GdDwaPlanner planner = *GdDwaPlanner::create();
  const DynamicWindow w(planner.windowParams(), {}, scanOf(field));
  const double phi = planner.safeDirection(w, {3.0, 0.0});
  // The corridor of half-width 0.165 m must pass the circle of radius 0.2 at 0.8 m.
  EXPECT_GT(std::abs(phi), std::asin((0.2 + 0.165) / 0.8) - 0.02);
  EXPECT_LT(std::abs(phi), 0.7);
}

// A small seeded sample of the benchmark's scenes (the full 500 run is `airground bench
// planners`): both planners reach goals without collisions, and GD-DWA spends at least 4×
// fewer cost evaluations per cycle at the same window discretisation.
class SeededScenes : public ::testing::Test {
protected:
  static void SetUpTestSuite() { scenes_ = new std::vector<PlannerScene>(generatePlannerScenes(8, 42)); }
  static void TearDownTestSuite() { delete scenes_; }
  static std::vector<PlannerScene>* scenes_;
};
std::vector<PlannerScene>* SeededScenes::scenes_ = nullptr;

TEST_F(SeededScenes, GenerationIsDeterministicAndSolvable) {
  const auto again = generatePlannerScenes(8, 42);
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].goal, (*scenes_)[i].goal);
    EXPECT_EQ(again[i].field.circles.size(), (*scenes_)[i].field.circles.size());
    EXPECT_TRUE(isSolvable(again[i], PlannerSceneParams{}.solvable_clearance));
  }
}

TEST_F(SeededScenes, GdDwaNeedsFourTimesFewerEvaluationsWithoutCollisionsOrLostSuccesses) {
  const DwaPlanner dwa = *DwaPlanner::create();
  const GdDwaPlanner gd = *GdDwaPlanner::create();
  double dwa_evals = 0, gd_evals = 0;
  std::size_t dwa_cycles = 0, gd_cycles = 0;
  int dwa_successes = 0, gd_successes = 0;
  for (const PlannerScene& scene : *scenes_) {
    const EpisodeResult a = runPlannerEpisode(dwa, scene);
    const EpisodeResult b = runPlannerEpisode(gd, scene);
    EXPECT_FALSE(a.collision);
    EXPECT_FALSE(b.collision);
    dwa_successes += a.success;
    gd_successes += b.success;
    for (std::size_t e : a.cycle_evaluations) dwa_evals += e;
    for (std::size_t e : b.cycle_evaluations) gd_evals += e;
    dwa_cycles += a.cycle_evaluations.size();
    gd_cycles += b.cycle_evaluations.size();
  }
  ASSERT_GT(dwa_cycles, 0u);
  ASSERT_GT(gd_cycles, 0u);
  EXPECT_GT(gd_successes, 0);
  EXPECT_GE(gd_successes, dwa_successes);  // issue 4: a success rate no lower than DWA's
  EXPECT_GE((dwa_evals / dwa_cycles) / (gd_evals / gd_cycles), 4.0);
}

}  // namespace
}  // namespace airground::control
