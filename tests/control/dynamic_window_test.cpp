#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "airground/control/planners/dynamic_window.h"

namespace airground::control {
namespace {

// A scan of 360 beams with one return at (range, bearing) and nothing elsewhere.
LidarScan scanWithReturn(double range, double bearing_deg) {
  LidarScan scan;
  scan.ranges.assign(360, std::numeric_limits<double>::infinity());
  scan.ranges[static_cast<int>(std::lround(bearing_deg + 360)) % 360] = range;
  return scan;
}

TEST(DynamicWindow, SpansWhatTheAccelerationsReachInOnePeriod) {
  const DynamicWindow w(DynamicWindowParams{}, {0.1, 1.0}, scanWithReturn(3.0, 0));
  EXPECT_NEAR(w.window().v_min, 0.0, 1e-12);    // 0.1 − 0.25, clipped at min_linear_speed
  EXPECT_NEAR(w.window().v_max, 0.22, 1e-12);   // 0.1 + 0.25, clipped at max_linear_speed
  EXPECT_NEAR(w.window().w_min, 1.0 - 0.32, 1e-12);
  EXPECT_NEAR(w.window().w_max, 1.0 + 0.32, 1e-12);
  EXPECT_NEAR(w.linearSample(10), 0.22, 1e-12);
  EXPECT_NEAR(w.angularSample(0), 0.68, 1e-12);
}

TEST(DynamicWindow, FreeLengthStraightAheadStopsAtTheInflatedDisc) {
  const DynamicWindow w(DynamicWindowParams{}, {}, scanWithReturn(0.8, 0));
  EXPECT_NEAR(w.freeLength(0.2, 0.0), 0.8 - 0.135, 1e-9);
  EXPECT_NEAR(w.freeLength(0.2, 0.0), w.freeLength(0.1, 0.0), 1e-12);  // geometry only
}

TEST(DynamicWindow, FreeLengthAlongAnArcMeetsAReturnOnThatArc) {
  // Return on the circle of radius 1 about (0, 1), 30° along it: at chord bearing 15°
  // and chord length 2·sin(15°).
  LidarScan scan = scanWithReturn(2.0 * std::sin(M_PI / 12), 15);
  const DynamicWindow w(DynamicWindowParams{}, {}, scan);
  const double R = 1.0, r = 0.135;
  const double expected = R * (M_PI / 6 - std::acos((2 * R * R - r * r) / (2 * R * R)));
  EXPECT_NEAR(w.freeLength(0.2, 0.2), expected, 1e-9);
  EXPECT_NEAR(w.freeLength(0.2, -0.2), 1.0, 1e-12);  // turning right misses it: the cap
}

TEST(DynamicWindow, TurningInPlaceIsFreeUnlessTouching) {
  const DynamicWindow w(DynamicWindowParams{}, {}, scanWithReturn(0.3, 0));
  EXPECT_EQ(w.freeLength(0.0, 1.0), 1.0);
  LidarScan close = scanWithReturn(0.1, 0);
  close.range_min = 0.05;  // so that a return inside the robot's disc is valid
  const DynamicWindow touching(DynamicWindowParams{}, {}, close);
  EXPECT_EQ(touching.freeLength(0.0, 1.0), 0.0);  // the return is inside the robot
}

TEST(DynamicWindow, AllowsMovingAwayFromAReturnInsideTheMargin) {
  // At 0.12 m, the return is inside the inflated disc (0.135 m) but outside the robot.
  const DynamicWindow w(DynamicWindowParams{}, {}, scanWithReturn(0.125, 180));
  EXPECT_GT(w.freeLength(0.2, 0.0), 0.5);
  const DynamicWindow ahead(DynamicWindowParams{}, {}, scanWithReturn(0.125, 0));
  EXPECT_LT(ahead.freeLength(0.2, 0.0), 0.01);
}

TEST(DynamicWindow, AdmitsOnlySpeedsThatCanStopInTheFreeLength) {
  const DynamicWindow w(DynamicWindowParams{}, {}, scanWithReturn(3.0, 0));
  const double v = 0.2, need = v * 0.1 + v * v / (2 * 2.5);
  EXPECT_TRUE(w.isAdmissible(v, need + 1e-9));
  EXPECT_FALSE(w.isAdmissible(v, need - 1e-6));
  EXPECT_TRUE(w.isAdmissible(0.0, 0.0));
}

TEST(DynamicWindow, BrakesAfterTheCommandHoldWhenItIsLongerThanAPeriod) {
  // Over a lossy link one command may stay applied up to the base's time-out (0.5 s).
  DynamicWindowParams p;
  p.command_hold = 0.5;
  const DynamicWindow w(p, {}, scanWithReturn(3.0, 0));
  const double v = 0.2, need = v * 0.5 + v * v / (2 * 2.5);
  EXPECT_TRUE(w.isAdmissible(v, need + 1e-9));
  EXPECT_FALSE(w.isAdmissible(v, need - 1e-6));
  // Shorter than the period: the period still counts.
  p.command_hold = 0.05;
  const DynamicWindow brief(p, {}, scanWithReturn(3.0, 0));
  EXPECT_FALSE(brief.isAdmissible(v, v * 0.1 + v * v / 5.0 - 1e-6));
  for (const double bad : {-0.1, std::nan("")}) {
    p.command_hold = bad;
    const Status s = validate(p);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("window.command_hold"), std::string::npos) << s.error().message;
  }
}

TEST(DynamicWindow, PredictsTheArcOfEquationFour) {
  const DynamicWindow w(DynamicWindowParams{}, {}, scanWithReturn(3.0, 0));
  const Pose2D p = w.predict(0.2, 0.0);
  EXPECT_NEAR(p.position.x(), 0.2 * 1.5, 1e-12);
  const Pose2D q = w.predict(0.2, M_PI / 1.5);  // half a turn over the horizon
  EXPECT_NEAR(q.position.x(), 0.0, 1e-12);
  EXPECT_NEAR(q.position.y(), 2 * 0.2 / (M_PI / 1.5), 1e-12);
}

TEST(DynamicWindowParams, RejectsNegativeOrZeroLimits) {
  DynamicWindowParams p;
  p.max_linear_acceleration = 0.0;
  Status s = validate(p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("window.max_linear_acceleration"), std::string::npos);
  p = {};
  p.max_angular_speed = -1.0;
  EXPECT_FALSE(validate(p).ok());
  p = {};
  p.linear_samples = 1;
  EXPECT_FALSE(validate(p).ok());
  p = {};
  p.horizon = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(validate(p).ok());
}

}  // namespace
}  // namespace airground::control
