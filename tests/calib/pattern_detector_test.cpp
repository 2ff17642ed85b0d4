#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "airground/calib/pattern_detector.h"
#include "airground/calib/synthetic_calibration.h"
#include "calibration_target_renderer.h"
#include "point_rms.h"

namespace airground::calib {

// gtest prints each parameter in the test's name and in its failures: the pattern by its
// name, not its bytes (outside the unnamed namespace, for argument-dependent lookup).
static void PrintTo(PatternKind kind, std::ostream* os) { *os << patternKindName(kind); }

namespace {

PinholeCamera testCamera() {
  PinholeCamera camera;
  camera.K = cv::Matx33d(600.0, 0, 322.5, 0, 596.0, 238.5, 0, 0, 1);
  camera.distortion = {-0.12, 0, 0, 0, 0};
  camera.image_size = {640, 480};
  return camera;
}

/// RMS distance, per view, between the points detectPattern finds on rendered views of a
/// pattern and the projections of the pattern's points.
std::vector<double> renderedPatternErrors(PatternKind kind) {
  PatternSpec spec;
  spec.kind = kind;
  if (spec.kind == PatternKind::circles) { spec.cols = 7; spec.rows = 5; }
  if (spec.kind == PatternKind::charuco) { spec.cols = 8; spec.rows = 6; spec.marker_m = 0.022; }
  EXPECT_TRUE(validatePattern(spec).ok());
  const PinholeCamera camera = testCamera();
  std::mt19937_64 rng(7);
  // Moderate views: under strong tilt, circle-blob centroids drift from the projected
  // centres (perspective bias of circle grids), which is not a detector fault.
  TargetPoseSamplingParams moderate;
  moderate.max_tilt_deg = 25.0;
  moderate.min_distance_factor = 1.3;
  moderate.max_distance_factor = 2.5;
  const auto poses = sampleTargetPoses(spec, camera, 3, rng, moderate);
  EXPECT_EQ(poses.size(), 3u);
  CalibrationTargetRenderer renderer(spec, camera);
  std::vector<double> errors;
  for (size_t v = 0; v < poses.size(); ++v) {
    const cv::Mat image = renderer.render(poses[v], rng);
    const PatternObservation observation = detectPattern(image, spec);
    EXPECT_TRUE(observation.found) << "view " << v << ": " << observation.reason;
    if (!observation.found) continue;
    errors.push_back(rmsDistance(observation.image_points, camera.project(observation.object_points, poses[v])));
  }
  return errors;
}

TEST(PatternDetection, FindsRenderedChessboardCornersWithinATenthOfAPixelRms) {
  // Chessboard corners are exact to the renderer's anti-aliasing.
  const std::vector<double> errors = renderedPatternErrors(PatternKind::chessboard);
  ASSERT_EQ(errors.size(), 3u);
  for (size_t v = 0; v < errors.size(); ++v) EXPECT_LT(errors[v], 0.1) << "view " << v;
}

class BiasedPatternDetection : public ::testing::TestWithParam<PatternKind> {};

TEST_P(BiasedPatternDetection, FindsRenderedPatternPointsWithinFifteenHundredthsOfAPixelRms) {
  // Looser than the chessboard, for two known biases: a circle's blob centroid is not the
  // projection of its centre under perspective, and charuco corners are refined in the
  // small window clear of the markers. On these tilted views with small squares both reach
  // 0.10–0.13 px (charuco 0.134 px on one view, circles 0.101 px on another draw).
  const std::vector<double> errors = renderedPatternErrors(GetParam());
  ASSERT_EQ(errors.size(), 3u);
  for (size_t v = 0; v < errors.size(); ++v) EXPECT_LT(errors[v], 0.15) << "view " << v;
}

INSTANTIATE_TEST_SUITE_P(CirclesAndCharuco, BiasedPatternDetection,
                         ::testing::Values(PatternKind::circles, PatternKind::charuco));

/// Largest distance between the points of two observations, index by index.
double largestPointDistance(const PatternObservation& a, const PatternObservation& b) {
  double largest = 0.0;
  for (size_t k = 0; k < a.image_points.size(); ++k) {
    largest = std::max(largest, static_cast<double>(cv::norm(a.image_points[k] - b.image_points[k])));
  }
  return largest;
}

/// Views of a 9 × 6 board turned by any angle about the optical axis (a board held upside
/// down included), where both of OpenCV's detectors find it.
struct TurnedBoardViews {
  PatternSpec spec;  // 9 × 6 corners: odd × even, so its 180° turn is told apart
  std::vector<cv::Mat> images;
  TurnedBoardViews() {
    const PinholeCamera camera = testCamera();
    std::mt19937_64 rng(31);
    TargetPoseSamplingParams turned;
    turned.max_roll_deg = 180.0;
    turned.max_tilt_deg = 30.0;
    turned.min_distance_factor = 1.2;
    turned.max_distance_factor = 1.6;
    CalibrationTargetRenderer renderer(spec, camera);
    for (const auto& cTo : sampleTargetPoses(spec, camera, 6, rng, turned)) images.push_back(renderer.render(cTo, rng));
  }
};

PatternObservation detectWith(const cv::Mat& image, const PatternSpec& spec, ChessboardDetector detector) {
  PatternDetectorParams params;
  params.chessboard_detector = detector;
  return detectPattern(image, spec, params);
}

TEST(ChessboardDetection, SectorBasedDetectorGivesTheCornersInTheClassicDetectorsOrder) {
  const TurnedBoardViews views;
  ASSERT_EQ(views.images.size(), 6u);
  for (size_t v = 0; v < views.images.size(); ++v) {
    const PatternObservation classic = detectWith(views.images[v], views.spec, ChessboardDetector::classic);
    const PatternObservation sector = detectWith(views.images[v], views.spec, ChessboardDetector::sector_based);
    ASSERT_TRUE(classic.found) << "view " << v << ": " << classic.reason;
    ASSERT_TRUE(sector.found) << "view " << v << ": " << sector.reason;
    EXPECT_LT(largestPointDistance(classic, sector), 0.2) << "view " << v;
  }
}

TEST(ChessboardDetection, ClassicOrderUndoesATurnedOrMirroredGrid) {
  const TurnedBoardViews views;
  const cv::Size grid = patternGridSize(views.spec);
  const PatternObservation classic = detectWith(views.images[0], views.spec, ChessboardDetector::classic);
  ASSERT_TRUE(classic.found) << classic.reason;
  const std::vector<cv::Point2f>& p = classic.image_points;
  std::vector<cv::Point2f> turned(p.rbegin(), p.rend()), rows_mirrored = p, columns_mirrored;
  for (int r = 0; r < grid.height; ++r) {
    std::reverse(rows_mirrored.begin() + r * grid.width, rows_mirrored.begin() + (r + 1) * grid.width);
  }
  for (int r = grid.height - 1; r >= 0; --r) {
    columns_mirrored.insert(columns_mirrored.end(), p.begin() + r * grid.width, p.begin() + (r + 1) * grid.width);
  }
  EXPECT_EQ(chessboardCornersInClassicOrder(views.images[0], grid, p), p);
  EXPECT_EQ(chessboardCornersInClassicOrder(views.images[0], grid, turned), p);
  EXPECT_EQ(chessboardCornersInClassicOrder(views.images[0], grid, rows_mirrored), p);
  EXPECT_EQ(chessboardCornersInClassicOrder(views.images[0], grid, columns_mirrored), p);
}

}  // namespace
}  // namespace airground::calib
