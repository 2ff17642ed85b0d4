#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "airground/calib/chessboard_scene.h"
#include "airground/calib/pattern_detector.h"
#include "airground/calib/synthetic_calibration.h"
#include "point_rms.h"

namespace airground::calib {
namespace {

struct SceneViews {
  PatternSpec spec = SyntheticIntrinsicsParams{}.pattern;
  PinholeCamera camera = referenceSyntheticCamera();
  vpCameraParameters cam = renderableCamera(camera).value();
  ChessboardScene scene = ChessboardScene::create(spec, vpHomogeneousMatrix(vpTranslationVector(0.3, -0.2, 0.0),
                                                                            vpRotationMatrix{0, 1, 0, 1, 0, 0, 0, 0, -1}))
                              .value();
  std::vector<vpHomogeneousMatrix> poses;
  SceneViews() {
    std::mt19937_64 rng(21);
    poses = sampleTargetPoses(spec, camera, 3, rng);
  }
};

TEST(ChessboardScene, DetectedCornersOfTheRenderedBoardMatchTheProjectedTruth) {
  const SceneViews s;
  ASSERT_EQ(s.poses.size(), 3u);
  for (const vpHomogeneousMatrix& cTo : s.poses) {
    const cv::Mat image = s.scene.render(cTo, s.cam, s.camera.image_size, {});
    const PatternObservation observation = detectPattern(image, s.spec);
    ASSERT_TRUE(observation.found) << observation.reason;
    EXPECT_LT(rmsDistance(observation.image_points, s.scene.project(cTo, s.cam)), 0.1);
  }
}

TEST(ChessboardScene, CornerOffsetsMoveTheDetectedCornersByThatMuch) {
  const SceneViews s;
  std::mt19937_64 rng(22);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (const vpHomogeneousMatrix& cTo : s.poses) {
    std::vector<cv::Point2d> offsets, moved = s.scene.project(cTo, s.cam);
    for (cv::Point2d& p : moved) {
      offsets.emplace_back(noise(rng), noise(rng));
      p += offsets.back();
    }
    const PatternObservation observation = detectPattern(s.scene.render(cTo, s.cam, s.camera.image_size, {}, offsets), s.spec);
    ASSERT_TRUE(observation.found) << observation.reason;
    // The corners follow their 0.5 px offsets to within the detector's own error.
    EXPECT_LT(rmsDistance(observation.image_points, moved), 0.1);
  }
}

TEST(ChessboardScene, RefusesPatternsAndCamerasTheRendererCannotDraw) {
  PatternSpec circles = SyntheticIntrinsicsParams{}.pattern;
  circles.kind = PatternKind::circles;
  EXPECT_FALSE(ChessboardScene::create(circles, vpHomogeneousMatrix(0, 0, 0, M_PI, 0, 0)).ok());
  PatternSpec board = SyntheticIntrinsicsParams{}.pattern;
  EXPECT_FALSE(ChessboardScene::create(board, vpHomogeneousMatrix()).ok()) << "a board standing upright";
  PinholeCamera tangential = referenceSyntheticCamera();
  tangential.distortion[2] = 1e-3;
  EXPECT_FALSE(renderableCamera(tangential).ok());
}

}  // namespace
}  // namespace airground::calib
