#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <limits>

#include "airground/control/quadrotor/quadrotor_controller.h"

namespace airground::control {
namespace {

QuadrotorController controller(const QuadrotorControllerParams& p = {}) {
  return *QuadrotorController::create(p, QuadrotorParams{});
}

TEST(QuadrotorController, CommandsTheWeightAndNoTorqueAtTheReference) {
  QuadrotorState s;
  s.position = {1.0, 2.0, 1.0};
  auto c = controller().compute(s, {s.position, Eigen::Vector3d::Zero(), 0.0});
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->input.thrust, 0.42 * 9.81, 1e-12);
  EXPECT_LT(c->input.torque.norm(), 1e-12);
}

TEST(QuadrotorController, PushesUpWhenBelowTheReference) {
  QuadrotorState s;
  auto c = controller().compute(s, {Eigen::Vector3d(0.0, 0.0, 0.05), Eigen::Vector3d::Zero(), 0.0});
  ASSERT_TRUE(c.ok());
  // Linear region of eq. 5: ΔF = K_pt·K_dt·0.05 = 5·3·0.05.
  EXPECT_NEAR(c->input.thrust - 0.42 * 9.81, 0.75, 1e-12);
}

TEST(QuadrotorController, TiltsTowardAReferenceAhead) {
  QuadrotorState s;
  auto c = controller().compute(s, {Eigen::Vector3d(0.1, 0.0, 0.0), Eigen::Vector3d::Zero(), 0.0});
  ASSERT_TRUE(c.ok());
  EXPECT_GT(c->force.x(), 0.0);
  EXPECT_GT((c->desired_attitude * Eigen::Vector3d::UnitZ()).x(), 0.0);
  EXPECT_GT(c->input.torque.y(), 0.0);  // pitch nose-down about y_B to lean forward
}

TEST(QuadrotorController, LimitsTheTiltOfTheThrustDirection) {
  QuadrotorState s;
  auto c = controller().compute(s, {Eigen::Vector3d(50.0, 0.0, 0.0), Eigen::Vector3d::Zero(), 0.0});
  ASSERT_TRUE(c.ok());
  const double tilt = std::acos(c->force.normalized().z());
  EXPECT_LE(tilt, QuadrotorControllerParams{}.max_tilt + 1e-12);
}

TEST(QuadrotorController, RejectsNonPositiveGainsAndLimits) {
  QuadrotorControllerParams p;
  p.kp_translation.x() = 0.0;
  auto c = QuadrotorController::create(p, QuadrotorParams{});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("controller.kp_translation"), std::string::npos);
  p = {};
  p.beta_p = -1.0;
  EXPECT_FALSE(QuadrotorController::create(p, QuadrotorParams{}).ok());
  p = {};
  p.max_thrust = 1.0;  // below the weight
  EXPECT_FALSE(QuadrotorController::create(p, QuadrotorParams{}).ok());
}

TEST(QuadrotorController, RejectsNonFiniteStateOrReference) {
  QuadrotorState s;
  s.position.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(controller().compute(s, {}).ok());
  QuadrotorReference r;
  r.yaw = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(controller().compute(QuadrotorState{}, r).ok());
}

}  // namespace
}  // namespace airground::control
