#include <gtest/gtest.h>

#include "airground/control/quadrotor/saturation.h"

namespace airground::control {
namespace {

TEST(Saturation, PassesVectorsInsideTheBallUnchanged) {
  const Eigen::Vector3d lambda(0.3, -0.2, 0.1);
  EXPECT_EQ(saturate(lambda, 1.0), lambda);
}

TEST(Saturation, ReturnsBetaTimesElementWiseSignOutsideTheBall) {
  const Eigen::Vector3d out = saturate(Eigen::Vector3d(3.0, -0.01, 0.5), 2.0);
  EXPECT_EQ(out, Eigen::Vector3d(2.0, -2.0, 2.0));
}

TEST(Saturation, KeepsZeroComponentsAtZeroWhenSaturated) {
  EXPECT_EQ(saturate(Eigen::Vector3d(0.0, 5.0, 0.0), 1.0), Eigen::Vector3d(0.0, 1.0, 0.0));
}

TEST(Saturation, SaturatesOnTheBoundaryNormEqualToBeta) {
  EXPECT_EQ(saturate(Eigen::Vector3d(0.0, 0.0, -1.0), 1.0), Eigen::Vector3d(0.0, 0.0, -1.0));
  EXPECT_EQ(saturate(Eigen::Vector3d(0.6, 0.8, 0.0), 1.0), Eigen::Vector3d(1.0, 1.0, 0.0));
}

}  // namespace
}  // namespace airground::control
