#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "airground/control/trajectory/trapezoidal_profile.h"
#include "airground/control/trajectory/waypoint_trajectory.h"

namespace airground::control {
namespace {

TEST(TrapezoidalProfile, StaysWithinTheSpeedAndAccelerationBounds) {
  auto p = TrapezoidalProfile::create(3.0, 0.2, 0.5);
  ASSERT_TRUE(p.ok());
  const double dt = 1e-3;
  ProfileSample prev = p->sample(0.0);
  for (double t = dt; t <= p->duration(); t += dt) {
    const ProfileSample s = p->sample(t);
    EXPECT_LE(s.speed, 0.2 + 1e-12);
    EXPECT_GE(s.speed, 0.0);
    EXPECT_LE(std::abs(s.acceleration), 0.5 + 1e-12);
    EXPECT_LE(std::abs(s.speed - prev.speed) / dt, 0.5 + 1e-6);  // speed is continuous
    EXPECT_GE(s.distance, prev.distance);
    prev = s;
  }
}

TEST(TrapezoidalProfile, ArrivesExactlyAtRestAtTheEnd) {
  auto p = TrapezoidalProfile::create(3.0, 0.2, 0.5);
  ASSERT_TRUE(p.ok());
  EXPECT_DOUBLE_EQ(p->duration(), 3.0 / 0.2 + 0.2 / 0.5);  // cruise plus one ramp time
  const ProfileSample end = p->sample(p->duration());
  EXPECT_EQ(end.distance, 3.0);
  EXPECT_EQ(end.speed, 0.0);
  EXPECT_EQ(p->sample(1e9).distance, 3.0);
  EXPECT_NEAR(p->sample(p->duration() - 1e-9).distance, 3.0, 1e-9);
}

TEST(TrapezoidalProfile, BecomesATriangleOnShortSegments) {
  auto p = TrapezoidalProfile::create(0.02, 0.2, 0.5);
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p->peakSpeed(), std::sqrt(0.02 * 0.5), 1e-12);
  EXPECT_NEAR(p->duration(), 2.0 * std::sqrt(0.02 / 0.5), 1e-12);
  EXPECT_NEAR(p->sample(p->duration() / 2).distance, 0.01, 1e-12);
}

TEST(TrapezoidalProfile, ZeroLengthTakesNoTime) {
  auto p = TrapezoidalProfile::create(0.0, 0.2, 0.5);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->duration(), 0.0);
  EXPECT_EQ(p->sample(1.0).distance, 0.0);
}

TEST(TrapezoidalProfile, RejectsNonPositiveLimitsAndNegativeLength) {
  EXPECT_FALSE(TrapezoidalProfile::create(1.0, 0.0, 0.5).ok());
  EXPECT_FALSE(TrapezoidalProfile::create(1.0, 0.2, -0.5).ok());
  EXPECT_FALSE(TrapezoidalProfile::create(-1.0, 0.2, 0.5).ok());
  auto p = TrapezoidalProfile::create(1.0, std::numeric_limits<double>::quiet_NaN(), 0.5);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("max_speed"), std::string::npos);
}

TEST(WaypointTrajectory, PassesEveryWaypointAtRestWithSpeedAtMostEpsilon) {
  const std::vector<Eigen::Vector3d> wps{{0, 0, 1}, {1, 0, 1}, {1, 2, 1}, {-0.5, 2, 1}};
  auto t = WaypointTrajectory::create(wps, {0.15, 0.3});
  ASSERT_TRUE(t.ok());
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const TrajectorySample s = t->sample(t->arrivalTime(i));
    EXPECT_TRUE(s.position.isApprox(wps[i], 1e-9)) << "waypoint " << i;
    EXPECT_LT(s.velocity.norm(), 1e-9);
  }
  for (double time = 0.0; time < t->duration(); time += 0.01) {
    const TrajectorySample s = t->sample(time);
    EXPECT_LE(s.velocity.norm(), 0.15 + 1e-12);
    EXPECT_LE(s.acceleration.norm(), 0.3 + 1e-12);
    EXPECT_NEAR(s.position.z(), 1.0, 1e-12);
  }
}

TEST(WaypointTrajectory, RejectsNoWaypointsNonFiniteOnesAndBadLimits) {
  EXPECT_FALSE(WaypointTrajectory::create({}).ok());
  auto r = WaypointTrajectory::create({{0, 0, 0}, {std::numeric_limits<double>::infinity(), 0, 0}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("waypoints[1]"), std::string::npos);
  EXPECT_FALSE(WaypointTrajectory::create({{0, 0, 0}}, {-1.0, 0.2}).ok());
}

}  // namespace
}  // namespace airground::control
