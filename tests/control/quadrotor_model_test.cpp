#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "airground/control/quadrotor/quadrotor_model.h"

namespace airground::control {
namespace {

QuadrotorModel model() { return *QuadrotorModel::create(); }

TEST(QuadrotorModel, FallsFreelyWithoutThrust) {
  auto s = model().step(QuadrotorState{}, {}, {}, 1.0);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s->position.z(), -0.5 * 9.81, 1e-9);
  EXPECT_NEAR(s->velocity.z(), -9.81, 1e-9);
}

TEST(QuadrotorModel, HoversWithThrustEqualToWeight) {
  const QuadrotorModel m = model();
  QuadrotorInput hover;
  hover.thrust = m.params().mass * m.params().gravity;
  auto s = m.step(QuadrotorState{}, hover, {}, 2.0);
  ASSERT_TRUE(s.ok());
  EXPECT_LT(s->position.norm(), 1e-12);
}

TEST(QuadrotorModel, ForceDisturbanceAcceleratesAlongIt) {
  const QuadrotorModel m = model();
  QuadrotorInput hover;
  hover.thrust = m.params().mass * m.params().gravity;
  QuadrotorDisturbance gust;
  gust.force = {0.0, 0.42, 0.0};  // 1 m/s² on 0.42 kg
  auto s = m.step(QuadrotorState{}, hover, gust, 1.0);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s->position.y(), 0.5, 1e-9);
}

TEST(QuadrotorModel, YawTorqueSpinsUpAtTorqueOverInertia) {
  const QuadrotorModel m = model();
  QuadrotorInput in;
  in.torque = {0.0, 0.0, 1e-3};
  auto s = m.step(QuadrotorState{}, in, {}, 0.5);
  ASSERT_TRUE(s.ok());
  const double alpha = 1e-3 / m.params().inertia.z();
  EXPECT_NEAR(s->angular_velocity.z(), alpha * 0.5, 1e-9);
  const double yaw = 2.0 * std::atan2(s->attitude.z(), s->attitude.w());
  EXPECT_NEAR(yaw, 0.5 * alpha * 0.25, 1e-6);
}

TEST(QuadrotorModel, TiltedThrustPushesAlongTheBodyZAxis) {
  const QuadrotorModel m = model();
  QuadrotorState s;
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));  // roll right-hand about x
  QuadrotorInput in;
  in.thrust = 1.0;
  auto next = m.step(s, in, {}, 0.01);
  ASSERT_TRUE(next.ok());
  EXPECT_LT(next->velocity.y(), 0.0);  // z_B leans toward −y
}

TEST(QuadrotorModel, SplitsLongStepsIntoSubStepsOfAtMostTwoMilliseconds) {
  const QuadrotorModel m = model();
  QuadrotorState s;
  s.angular_velocity = {1.0, -0.5, 2.0};
  QuadrotorInput in;
  in.thrust = 5.0;
  in.torque = {1e-3, 2e-3, -1e-3};
  auto once = m.step(s, in, {}, 0.1);
  QuadrotorState many = s;
  for (int i = 0; i < 50; ++i) many = *m.step(many, in, {}, 0.002);
  ASSERT_TRUE(once.ok());
  EXPECT_TRUE(once->position.isApprox(many.position, 1e-12));
  EXPECT_TRUE(once->attitude.coeffs().isApprox(many.attitude.coeffs(), 1e-12));
}

TEST(QuadrotorModel, RejectsNonPositiveParameters) {
  QuadrotorParams p;
  p.mass = 0.0;
  auto m = QuadrotorModel::create(p);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("quadrotor.mass"), std::string::npos);
  p = {};
  p.inertia.y() = -1.0;
  EXPECT_FALSE(QuadrotorModel::create(p).ok());
}

TEST(QuadrotorModel, RejectsNonFiniteStateAndBadStep) {
  const QuadrotorModel m = model();
  QuadrotorState s;
  s.velocity.x() = std::numeric_limits<double>::quiet_NaN();
  auto r = m.step(s, {}, {}, 0.01);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("state"), std::string::npos);
  EXPECT_FALSE(m.step(QuadrotorState{}, {}, {}, 0.0).ok());
  EXPECT_FALSE(m.step(QuadrotorState{}, {}, {}, -0.01).ok());
  QuadrotorInput in;
  in.thrust = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(m.step(QuadrotorState{}, in, {}, 0.01).ok());
}

}  // namespace
}  // namespace airground::control
