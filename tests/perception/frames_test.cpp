#include "airground/perception/frames.h"

#include <gtest/gtest.h>
#include <visp3/core/vpRxyzVector.h>

namespace airground::perception {
namespace {

void expectSame(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b, double tol = 1e-12) {
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) EXPECT_NEAR(a[r][c], b[r][c], tol) << r << "," << c;
}

TEST(Frames, DownwardCameraSeesTheFloorBelowAlongItsOpticalAxis) {
  // A UAV 2 m up at (1, 3) in I, heading along I's x; a marker 0.1 m ahead of it on the floor.
  const vpHomogeneousMatrix iTb(vpTranslationVector(1.0, 3.0, 2.0), vpRotationMatrix());
  const vpHomogeneousMatrix bTc = downwardCameraInBody();
  // The camera sees it 2 m along z, above the image centre (forward is image up, y < 0).
  const vpHomogeneousMatrix cTm(vpTranslationVector(0.0, -0.1, 2.0),
                                vpRotationMatrix(vpRxyzVector(M_PI, 0.0, 0.0)) *
                                    vpRotationMatrix(vpRxyzVector(0.0, 0.0, M_PI / 2)));
  const vpHomogeneousMatrix iTm = markerInInertialFrame(iTb, bTc, cTm);
  EXPECT_NEAR(iTm[0][3], 1.1, 1e-12);
  EXPECT_NEAR(iTm[1][3], 3.0, 1e-12);
  EXPECT_NEAR(iTm[2][3], 0.0, 1e-12);
  // The marker's z (out of it) points up in I.
  EXPECT_NEAR(iTm[2][2], 1.0, 1e-12);
}

TEST(Frames, DownwardCameraAxesAreRightOfBodyAndDown) {
  const vpHomogeneousMatrix bTc = downwardCameraInBody(vpTranslationVector(0.05, 0, -0.02));
  EXPECT_NEAR(bTc[1][0], -1.0, 1e-15);  // C's x = −B's y (right)
  EXPECT_NEAR(bTc[0][1], -1.0, 1e-15);  // C's y = −B's x (image down = backwards)
  EXPECT_NEAR(bTc[2][2], -1.0, 1e-15);  // C's z = −B's z (down)
  EXPECT_TRUE(bTc.getRotationMatrix().isARotationMatrix());
  EXPECT_NEAR(bTc[0][3], 0.05, 1e-15);
}

TEST(Frames, ComposesInTheOrderITBThenBTCThenCTM) {
  const vpHomogeneousMatrix a(0.1, 0.2, 0.3, 0.1, -0.2, 0.3);
  const vpHomogeneousMatrix b(-0.4, 0.0, 0.1, 0.5, 0.0, -0.1);
  const vpHomogeneousMatrix c(0.0, 0.3, 1.0, 0.0, 0.2, 0.7);
  expectSame(markerInInertialFrame(a, b, c), a * (b * c));
  vpHomogeneousMatrix product = markerInInertialFrame(a, b, c);
  expectSame(product * c.inverse() * b.inverse(), a, 1e-12);
}

TEST(Frames, QuaternionsAreScalarFirstInOurApiAndScalarLastInVisp) {
  const Quaternion q{0.5, 0.5, -0.5, 0.5};
  const vpQuaternionVector v = toVisp(q);
  EXPECT_DOUBLE_EQ(v[0], 0.5);   // x
  EXPECT_DOUBLE_EQ(v[1], -0.5);  // y
  EXPECT_DOUBLE_EQ(v[2], 0.5);   // z
  EXPECT_DOUBLE_EQ(v[3], 0.5);   // w
  const Quaternion back = fromVisp(v);
  EXPECT_DOUBLE_EQ(back.w, q.w);
  EXPECT_DOUBLE_EQ(back.y, q.y);
}

TEST(Frames, QuaternionOfARotationAboutZIsHamiltons) {
  const double angle = 0.8;
  const vpRotationMatrix R(vpRxyzVector(0.0, 0.0, angle));
  const Quaternion q = quaternionOf(R);
  EXPECT_NEAR(q.w, std::cos(angle / 2), 1e-12);
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 0.0, 1e-12);
  EXPECT_NEAR(q.z, std::sin(angle / 2), 1e-12);
  // Hamilton: the rotation maps x to (cos, sin, 0).
  const vpRotationMatrix back = rotationOf(q);
  EXPECT_NEAR(back[0][0], std::cos(angle), 1e-12);
  EXPECT_NEAR(back[1][0], std::sin(angle), 1e-12);
}

TEST(Frames, QuaternionIsInTheHemisphereWNonNegative) {
  const vpRotationMatrix R(vpRxyzVector(0.0, 0.0, 3.0 * M_PI / 2));  // 270° → w < 0 or > 0
  const Quaternion q = quaternionOf(R);
  EXPECT_GE(q.w, 0.0);
  const vpRotationMatrix back = rotationOf(q);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) EXPECT_NEAR(back[r][c], R[r][c], 1e-12);
}

TEST(Frames, PoseOfTranslationAndQuaternion) {
  const Quaternion q = quaternionOf(vpRotationMatrix(vpRxyzVector(0.3, -0.2, 0.1)));
  const vpHomogeneousMatrix M = poseOf(vpTranslationVector(1, 2, 3), q);
  expectSame(M, vpHomogeneousMatrix(vpTranslationVector(1, 2, 3),
                                    vpRotationMatrix(vpRxyzVector(0.3, -0.2, 0.1))),
             1e-12);
}

}  // namespace
}  // namespace airground::perception
