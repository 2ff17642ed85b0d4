#include "airground/perception/marker_pose.h"

#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpPoint.h>
#include <visp3/core/vpRxyzVector.h>

namespace airground::perception {
namespace {

constexpr double kSide = 0.1;

std::array<vpImagePoint, 4> project(const vpHomogeneousMatrix& cMo, const CameraModel& camera) {
  std::array<vpImagePoint, 4> corners;
  const auto object = markerCornersInMarkerFrame(kSide);
  for (size_t i = 0; i < 4; ++i) {
    vpPoint p(object[i][0], object[i][1], object[i][2]);
    p.track(cMo);
    corners[i] = normalizedToPixel(camera, p.get_x(), p.get_y());
  }
  return corners;
}

// A marker on the floor seen by a downward camera: marker y up appears as image up.
vpHomogeneousMatrix markerBelow(double x, double y, double z, double tilt_x_rad, double tilt_y_rad) {
  const vpHomogeneousMatrix facing(vpTranslationVector(x, y, z),
                                   vpRotationMatrix(vpRxyzVector(M_PI, 0.0, 0.0)));
  const vpHomogeneousMatrix tilt(vpTranslationVector(),
                                 vpRotationMatrix(vpRxyzVector(tilt_x_rad, tilt_y_rad, 0.0)));
  return facing * tilt;
}

void expectSamePose(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b, double tol) {
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 4; ++c) EXPECT_NEAR(a[r][c], b[r][c], tol) << r << "," << c;
}

TEST(MarkerPose, CornersAreTopLeftTopRightBottomRightBottomLeftOfAMarkerSeenUpright) {
  const CameraModel camera = pinholeCamera(256, 256, 160, 120, 320, 240);
  const auto corners = project(markerBelow(0, 0, 1.0, 0, 0), camera);
  EXPECT_LT(corners[0].get_u(), corners[1].get_u());  // TL left of TR
  EXPECT_LT(corners[0].get_v(), corners[3].get_v());  // TL above BL
  EXPECT_LT(corners[3].get_u(), corners[2].get_u());  // BL left of BR
}

TEST(MarkerPose, RecoversAKnownTiltedPoseExactly) {
  const CameraModel camera = pinholeCamera(256, 258, 161, 119, 320, 240);
  const vpHomogeneousMatrix truth = markerBelow(0.1, -0.05, 1.2, 0.35, -0.2);
  const auto pose = estimateMarkerPose(project(truth, camera), kSide, camera);
  ASSERT_TRUE(pose) << pose.error().message;
  expectSamePose(pose->cMo, truth, 1e-6);
  EXPECT_LT(pose->reprojection_error_px, 1e-6);
  EXPECT_FALSE(pose->ambiguous);
}

TEST(MarkerPose, RecoversExactlyHeadOnMarkersAtEveryQuarterTurn) {
  // Head-on, M's z faces C's: a half turn, where cv::Rodrigues loses the axis.
  const CameraModel camera = pinholeCamera(640, 640, 159.5, 119.5, 320, 240);
  for (int quarter = 0; quarter < 4; ++quarter) {
    const vpHomogeneousMatrix truth =
        markerBelow(-0.025, 0.0, 1.0, 0.0, 0.0) *
        vpHomogeneousMatrix(vpTranslationVector(),
                            vpRotationMatrix(vpRxyzVector(0.0, 0.0, quarter * M_PI / 2)));
    const auto pose = estimateMarkerPose(project(truth, camera), kSide, camera);
    ASSERT_TRUE(pose) << pose.error().message;
    expectSamePose(pose->cMo, truth, 1e-6);
  }
}

TEST(MarkerPose, UndistortsCornersWithTheOpenCvModel) {
  CameraModel camera = pinholeCamera(256, 256, 160, 120, 320, 240);
  camera.opencv_distortion = std::array<double, 5>{-0.3, 0.1, 0.002, -0.001, 0.0};
  const vpHomogeneousMatrix truth = markerBelow(0.35, 0.25, 1.0, 0.1, 0.15);
  const auto corners = project(truth, camera);
  const auto pose = estimateMarkerPose(corners, kSide, camera);
  ASSERT_TRUE(pose) << pose.error().message;
  expectSamePose(pose->cMo, truth, 1e-6);
  // Ignoring the distortion would put the marker elsewhere.
  const auto naive = estimateMarkerPose(corners, kSide, pinholeCamera(256, 256, 160, 120));
  ASSERT_TRUE(naive);
  EXPECT_GT((naive->cMo.getTranslationVector() - truth.getTranslationVector()).frobeniusNorm(),
            0.01);
}

TEST(MarkerPose, HeadOnNoisyMarkerIsFlaggedAmbiguous) {
  const CameraModel camera = pinholeCamera(256, 256, 160, 120, 320, 240);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  auto corners = project(markerBelow(0, 0, 1.4, 0.02, 0.0), camera);
  for (auto& c : corners) c.set_uv(c.get_u() + noise(rng), c.get_v() + noise(rng));
  const auto pose = estimateMarkerPose(corners, kSide, camera);
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_TRUE(pose->ambiguous) << pose->reprojection_error_px << " vs " << pose->alternative_error_px;
  EXPECT_LE(pose->reprojection_error_px, pose->alternative_error_px);
}

TEST(MarkerPose, HeadOnMarkerWithExactCornersIsFlaggedAmbiguous) {
  // Without noise both planar solutions reproject within hundredths of a pixel: their
  // ratio says nothing, their difference says the image cannot separate them.
  const CameraModel camera = pinholeCamera(256, 256, 160, 120, 320, 240);
  const auto pose = estimateMarkerPose(project(markerBelow(0, 0, 1.4, 0.02, 0.0), camera), kSide, camera);
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_LT(pose->alternative_error_px - pose->reprojection_error_px, MarkerPoseParams().ambiguity_margin_px);
  EXPECT_TRUE(pose->ambiguous) << pose->reprojection_error_px << " vs " << pose->alternative_error_px;
  MarkerPoseParams ratio_only;
  ratio_only.ambiguity_margin_px = 0.0;
  const auto by_ratio = estimateMarkerPose(project(markerBelow(0, 0, 1.4, 0.02, 0.0), camera), kSide, camera, ratio_only);
  ASSERT_TRUE(by_ratio);
  EXPECT_FALSE(by_ratio->ambiguous) << by_ratio->reprojection_error_px << " vs " << by_ratio->alternative_error_px;
}

TEST(MarkerPose, StronglyTiltedCloseMarkerIsNotAmbiguous) {
  const CameraModel camera = pinholeCamera(512, 512, 320, 240, 640, 480);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.1);
  const vpHomogeneousMatrix truth = markerBelow(0.05, 0, 0.4, 0.7, 0.0);
  auto corners = project(truth, camera);
  for (auto& c : corners) c.set_uv(c.get_u() + noise(rng), c.get_v() + noise(rng));
  const auto pose = estimateMarkerPose(corners, kSide, camera);
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_FALSE(pose->ambiguous);
  EXPECT_GT(pose->alternative_error_px, MarkerPoseParams().ambiguity_ratio * pose->reprojection_error_px);
  EXPECT_GT(pose->alternative_error_px - pose->reprojection_error_px, MarkerPoseParams().ambiguity_margin_px);
  expectSamePose(pose->cMo, truth, 0.02);
}

TEST(MarkerPose, DegenerateCornersAreAnErrorNotACrash) {
  const CameraModel camera = pinholeCamera(256, 256, 160, 120);
  std::array<vpImagePoint, 4> corners;
  corners.fill(vpImagePoint(100, 100));
  EXPECT_FALSE(estimateMarkerPose(corners, kSide, camera));
  EXPECT_FALSE(estimateMarkerPose(project(markerBelow(0, 0, 1, 0, 0), camera), 0.0, camera));
}

TEST(MarkerPose, AddMarkerPosesFillsEveryDetection) {
  const CameraModel camera = pinholeCamera(256, 256, 160, 120, 320, 240);
  const vpHomogeneousMatrix truth = markerBelow(-0.2, 0.1, 1.0, 0.3, 0.1);
  std::vector<MarkerDetection> detections(2);
  detections[0].corners = project(truth, camera);
  detections[1].corners.fill(vpImagePoint(5, 5));
  addMarkerPoses(detections, kSide, camera);
  ASSERT_TRUE(detections[0].cMo);
  expectSamePose(*detections[0].cMo, truth, 1e-6);
  EXPECT_FALSE(detections[1].cMo);
}

}  // namespace
}  // namespace airground::perception
