#include <gtest/gtest.h>

#include <cmath>

#include "airground/control/ground/scan_simulator.h"

namespace airground::control {
namespace {

ScanSimulator lds() { return *ScanSimulator::create(); }

TEST(ScanSimulator, HasTheLds01Geometry) {
  const LidarScan scan = lds().simulate(Pose2D{}, ObstacleField{});
  EXPECT_EQ(scan.size(), 360u);
  EXPECT_NEAR(scan.angle_increment, M_PI / 180, 1e-15);
  EXPECT_EQ(scan.range_min, 0.12);
  EXPECT_EQ(scan.range_max, 3.5);
  for (double r : scan.ranges) EXPECT_TRUE(std::isinf(r));  // nothing to hit
}

TEST(ScanSimulator, MeasuresACircleAheadAtItsNearSurface) {
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(2.0, 0.0), 0.3});
  const LidarScan scan = lds().simulate(Pose2D{}, field);
  EXPECT_NEAR(scan.ranges[0], 1.7, 1e-12);
  EXPECT_TRUE(std::isinf(scan.ranges[180]));
}

TEST(ScanSimulator, TurnsWithTheRobotHeading) {
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(0.0, 1.0), 0.2});  // to the north
  Pose2D pose;
  pose.heading = M_PI / 2;  // facing north: the circle is straight ahead
  EXPECT_NEAR(lds().simulate(pose, field).ranges[0], 0.8, 1e-12);
  pose.heading = 0.0;       // facing east: the circle is at +90°, beam 90
  EXPECT_NEAR(lds().simulate(pose, field).ranges[90], 0.8, 1e-12);
}

TEST(ScanSimulator, MeasuresBoxesAndPolygons) {
  ObstacleField field;
  BoxObstacle box;
  box.centre = {-1.0, 0.0};
  box.half_size = {0.2, 0.5};
  field.boxes.push_back(box);
  field.polygons.push_back({{{0.0, 1.5}, {1.0, 2.5}, {-1.0, 2.5}}});  // triangle to the north
  const LidarScan scan = lds().simulate(Pose2D{}, field);
  EXPECT_NEAR(scan.ranges[180], 0.8, 1e-12);
  EXPECT_NEAR(scan.ranges[90], 1.5, 1e-12);
  EXPECT_NEAR(scan.point(180).x(), -0.8, 1e-12);
}

TEST(ScanSimulator, ReportsReturnsCloserThanRangeMinAsInvalid) {
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(0.15, 0.0), 0.1});
  const LidarScan scan = lds().simulate(Pose2D{}, field);
  EXPECT_TRUE(std::isnan(scan.ranges[0]));
  EXPECT_FALSE(scan.isValidReturn(0));
}

TEST(ScanSimulator, IgnoresObstaclesBeyondRangeMax) {
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(4.0, 0.0), 0.3});
  EXPECT_TRUE(std::isinf(lds().simulate(Pose2D{}, field).ranges[0]));
}

TEST(ScanSimulator, AddsSeededNoiseOnlyWithAGenerator) {
  ScanSimulatorParams p;
  p.range_noise_stddev = 0.01;
  const ScanSimulator sim = *ScanSimulator::create(p);
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(2.0, 0.0), 0.3});
  EXPECT_NEAR(sim.simulate(Pose2D{}, field).ranges[0], 1.7, 1e-12);
  std::mt19937_64 a(7), b(7);
  const double ra = sim.simulate(Pose2D{}, field, &a).ranges[0];
  EXPECT_EQ(ra, sim.simulate(Pose2D{}, field, &b).ranges[0]);
  EXPECT_NE(ra, 1.7);
}

TEST(ScanSimulator, RejectsInvalidGeometry) {
  ScanSimulatorParams p;
  p.beam_count = 0;
  EXPECT_FALSE(ScanSimulator::create(p).ok());
  p = {};
  p.range_max = 0.1;  // below range_min
  EXPECT_FALSE(ScanSimulator::create(p).ok());
  p = {};
  p.range_noise_stddev = -0.1;
  EXPECT_FALSE(ScanSimulator::create(p).ok());
}

// A scan taken from one pose, seen from another (scanSeenFrom, the UGV's answer to late
// scans): its returns land where a scan taken from the second pose has them.
TEST(LidarScan, SeenFromAnotherPoseMatchesTheScanTakenThere) {
  ObstacleField field;
  field.circles.push_back({Eigen::Vector2d(1.5, 0.5), 0.2});
  field.circles.push_back({Eigen::Vector2d(-1.0, -0.1), 0.15});  // behind: bearings wrap past ±180°
  Pose2D then, now;
  now.position = Eigen::Vector2d(0.1, 0.05);
  now.heading = 0.4;
  const LidarScan taken = lds().simulate(then, field);
  const LidarScan there = lds().simulate(now, field);
  const LidarScan moved = scanSeenFrom(taken, then.position, then.heading, now.position, now.heading);
  ASSERT_EQ(moved.size(), there.size());
  int compared = 0, far_off = 0;
  for (std::size_t i = 0; i < there.size(); ++i) {
    if (!moved.isValidReturn(i) || !there.isValidReturn(i)) continue;
    ++compared;
    // Binned to the nearest beam: within half a beam's sweep of the surface (~1 cm at 1.5 m).
    far_off += std::abs(moved.ranges[i] - there.ranges[i]) > 0.03;
  }
  EXPECT_GT(compared, 15);
  EXPECT_EQ(far_off, 0);
  // Unmoved, the nearest return of each circle keeps its beam: the first circle at beam 18
  // from the origin; seen after turning by 0.4 rad (23°) it sits about 23 beams clockwise.
  auto nearest = [](const LidarScan& s, std::size_t from, std::size_t to) {
    std::size_t best = from;
    for (std::size_t i = from; i < to; ++i)
      if (s.ranges[i] < s.ranges[best]) best = i;
    return best;
  };
  const std::size_t before = nearest(taken, 0, 90), after = nearest(moved, 330, 360);
  EXPECT_NEAR(static_cast<double>(before), 18.0, 1.0);
  EXPECT_NEAR(static_cast<double>(after) - 360.0, static_cast<double>(nearest(there, 330, 360)) - 360.0, 1.0);
  // As the scan arrives over DDS (sensor_msgs/LaserScan's float angles): still a full
  // circle, the returns at negative bearings wrap onto the last beams instead of vanishing.
  LidarScan wired = taken;
  wired.angle_increment = static_cast<float>(taken.angle_increment);
  const LidarScan moved_wired = scanSeenFrom(wired, then.position, then.heading, now.position, now.heading);
  EXPECT_NEAR(static_cast<double>(nearest(moved_wired, 330, 360)), static_cast<double>(after), 1.0);
  EXPECT_TRUE(moved_wired.isValidReturn(nearest(moved_wired, 330, 360)));
  // The same pose: the same scan.
  const LidarScan same = scanSeenFrom(taken, then.position, then.heading, then.position, then.heading);
  for (std::size_t i = 0; i < taken.size(); ++i) {
    if (taken.isValidReturn(i)) {
      EXPECT_NEAR(same.ranges[i], taken.ranges[i], 1e-12) << i;
    }
  }
}

TEST(LidarScan, ValidationRejectsAnEmptyScan) {
  LidarScan scan;
  Status s = validateScan(scan);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("scan.ranges"), std::string::npos);
}

}  // namespace
}  // namespace airground::control
