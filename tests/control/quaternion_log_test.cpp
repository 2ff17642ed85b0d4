#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "airground/control/quadrotor/quaternion_log.h"

namespace airground::control {
namespace {

TEST(QuaternionLog, IsZeroAtTheIdentity) {
  EXPECT_TRUE(quaternionLog(Eigen::Quaterniond::Identity()).isZero(0.0));
}

TEST(QuaternionLog, TwiceTheLogIsTheRotationVector) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  for (double angle : {1e-8, 0.1, 1.0, 2.5, 3.1}) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    EXPECT_TRUE((2.0 * quaternionLog(q)).isApprox(angle * axis, 1e-9)) << "angle " << angle;
  }
}

TEST(QuaternionLog, ExpInvertsLog) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.0, 0.6, 0.8)));
  EXPECT_TRUE(quaternionExp(quaternionLog(q)).isApprox(q, 1e-12));
}

TEST(QuaternionLog, ShortestHemisphereFlipsNegativeScalarPart) {
  const Eigen::Quaterniond q(-0.5, 0.5, 0.5, 0.5);
  const Eigen::Quaterniond h = shortestHemisphere(q);
  EXPECT_GE(h.w(), 0.0);
  EXPECT_TRUE(h.coeffs().isApprox(-q.coeffs()));
  EXPECT_TRUE(h.toRotationMatrix().isApprox(q.toRotationMatrix()));
}

TEST(QuaternionLog, HemisphereChoiceTakesTheShortWayRound) {
  // A 300° rotation is −60° the short way; 2·ln of its w ≥ 0 representative says so.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(300.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  ASSERT_LT(q.w(), 0.0);
  const Eigen::Vector3d v = 2.0 * quaternionLog(shortestHemisphere(q));
  EXPECT_NEAR(v.z(), -60.0 * M_PI / 180.0, 1e-12);
}

}  // namespace
}  // namespace airground::control
