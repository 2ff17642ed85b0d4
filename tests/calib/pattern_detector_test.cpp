#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "airground/calib/pattern_detector.h"
#include "airground/calib/synthetic_calibration.h"
#include "calibration_target_renderer.h"
#include "point_rms.h"

namespace airground::calib {
namespace {

PinholeCamera testCamera() {
  PinholeCamera camera;
  camera.K = cv::Matx33d(600.0, 0, 322.5, 0, 596.0, 238.5, 0, 0, 1);
  camera.distortion = {-0.12, 0, 0, 0, 0};
  camera.image_size = {640, 480};
  return camera;
}

class PatternDetection : public ::testing::TestWithParam<PatternKind> {};

TEST_P(PatternDetection, FindsRenderedPatternPointsWithinATenthOfAPixelRms) {
  PatternSpec spec;
  spec.kind = GetParam();
  if (spec.kind == PatternKind::circles) { spec.cols = 7; spec.rows = 5; }
  if (spec.kind == PatternKind::charuco) { spec.cols = 8; spec.rows = 6; spec.marker_m = 0.022; }
  ASSERT_TRUE(validatePattern(spec).ok());
  const PinholeCamera camera = testCamera();
  std::mt19937_64 rng(7);
  // Moderate views: under strong tilt, circle-blob centroids drift from the projected
  // centres (perspective bias of circle grids), which is not a detector fault.
  TargetPoseSamplingParams moderate;
  moderate.max_tilt_deg = 25.0;
  moderate.min_distance_factor = 1.3;
  moderate.max_distance_factor = 2.5;
  const auto poses = sampleTargetPoses(spec, camera, 3, rng, moderate);
  ASSERT_EQ(poses.size(), 3u);
  CalibrationTargetRenderer renderer(spec, camera);
  for (const auto& cTo : poses) {
    const cv::Mat image = renderer.render(cTo, rng);
    const PatternObservation observation = detectPattern(image, spec);
    ASSERT_TRUE(observation.found) << observation.reason;
    const auto truth = camera.project(observation.object_points, cTo);
    EXPECT_LT(rmsDistance(observation.image_points, truth), 0.1);
  }
}

INSTANTIATE_TEST_SUITE_P(AllPatterns, PatternDetection,
                         ::testing::Values(PatternKind::chessboard, PatternKind::circles,
                                           PatternKind::charuco));

}  // namespace
}  // namespace airground::calib
