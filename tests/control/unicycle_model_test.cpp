#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "airground/control/ground/unicycle_model.h"

namespace airground::control {
namespace {

UnicycleState moving(double v, double omega) {
  UnicycleState s;
  s.velocity = {v, omega};
  return s;
}

TEST(UnicycleModel, DrivesStraightAtConstantSpeed) {
  const UnicycleModel m = *UnicycleModel::create();
  UnicycleState s = moving(0.2, 0.0);
  s.pose.heading = M_PI / 4;
  for (int i = 0; i < 100; ++i) s = *m.step(s, {0.2, 0.0}, 0.01);
  EXPECT_NEAR(s.pose.position.x(), 0.2 * std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(s.pose.position.y(), 0.2 * std::sin(M_PI / 4), 1e-12);
}

TEST(UnicycleModel, ClosesACircleOfRadiusVOverOmega) {
  const UnicycleModel m = *UnicycleModel::create();
  UnicycleState s = moving(0.2, 1.0);
  double max_y = 0.0;
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) {
    s = *m.step(s, {0.2, 1.0}, 2.0 * M_PI / steps);
    max_y = std::max(max_y, s.pose.position.y());
  }
  EXPECT_LT(s.pose.position.norm(), 1e-9);
  EXPECT_NEAR(max_y, 2.0 * 0.2, 1e-5);  // diameter 2·v/ω, to the left
  EXPECT_NEAR(s.pose.heading, 0.0, 1e-9);
}

TEST(UnicycleModel, RespectsAccelerationAndSpeedLimits) {
  const UnicycleModel m = *UnicycleModel::create();
  auto s = m.step(UnicycleState{}, {10.0, -10.0}, 0.02);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s->velocity.linear, 2.5 * 0.02, 1e-12);
  EXPECT_NEAR(s->velocity.angular, -3.2 * 0.02, 1e-12);
  UnicycleState fast = *s;
  for (int i = 0; i < 200; ++i) fast = *m.step(fast, {10.0, -10.0}, 0.02);
  EXPECT_DOUBLE_EQ(fast.velocity.linear, 0.22);
  EXPECT_DOUBLE_EQ(fast.velocity.angular, -2.84);
}

TEST(UnicycleModel, ReadsANonFiniteCommandAsStop) {
  const UnicycleModel m = *UnicycleModel::create();
  auto s = m.step(moving(0.2, 0.5), {std::numeric_limits<double>::quiet_NaN(), 0.0}, 0.02);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s->velocity.linear, 0.2 - 2.5 * 0.02, 1e-12);
  EXPECT_NEAR(s->velocity.angular, 0.5 - 3.2 * 0.02, 1e-12);
  EXPECT_TRUE(s->pose.position.allFinite());
}

TEST(UnicycleModel, RejectsNonFiniteStatesBadStepsAndLimits) {
  const UnicycleModel m = *UnicycleModel::create();
  UnicycleState bad;
  bad.pose.heading = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(m.step(bad, {}, 0.02).ok());
  EXPECT_FALSE(m.step(UnicycleState{}, {}, 0.0).ok());
  UnicycleParams p;
  p.max_linear_acceleration = -1.0;
  auto r = UnicycleModel::create(p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("max_linear_acceleration"), std::string::npos);
  p = {};
  p.max_angular_speed = 0.0;
  EXPECT_FALSE(UnicycleModel::create(p).ok());
}

TEST(WrapAngle, MapsIntoMinusPiExclusiveToPiInclusive) {
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * M_PI, 1e-12);
}

}  // namespace
}  // namespace airground::control
