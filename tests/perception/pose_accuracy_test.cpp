// Pose accuracy of the whole chain on the synthetic check (synthetic_marker_scene.h:
// 320×240, f = 256 px, 10 cm 4X4_50 markers at 0.8–1.6 m, a few degrees of tilt, blur,
// noise, strokes on half of them): robust detector → corners → marker_pose with the true
// camera. Acceptance: median translation error ≤ 1% of the distance.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "airground/perception/marker_dictionary.h"
#include "airground/perception/marker_pose.h"
#include "airground/perception/robust_marker_detector.h"
#include "synthetic_marker_scene.h"

namespace airground::perception {
namespace {

struct PoseErrors {
  std::vector<double> translation_fraction;  ///< ‖t̂ − t‖ / ‖t‖ per found marker
  int markers = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

vpImage<unsigned char> toVisp(const cv::Mat& grey) {
  vpImage<unsigned char> I(static_cast<unsigned>(grey.rows), static_cast<unsigned>(grey.cols));
  for (int r = 0; r < grey.rows; ++r)
    std::copy(grey.ptr<unsigned char>(r), grey.ptr<unsigned char>(r) + grey.cols,
              I[static_cast<unsigned>(r)]);
  return I;
}

// The frames, rendered once for every test of this file (rendering dominates the time).
const std::vector<test::Scene>& scenes() {
  static const std::vector<test::Scene> rendered = [] {
    std::mt19937_64 rng(2026);
    std::vector<test::Scene> out;
    for (int f = 0; f < 20; ++f)
      out.push_back(test::renderScene(**predefinedDictionary("4X4_50"), test::SceneOptions(), rng));
    return out;
  }();
  return rendered;
}

PoseErrors measure(MarkerDetector& detector) {
  const test::SceneOptions options;
  const CameraModel camera = pinholeCamera(options.focal_px, options.focal_px,
                                           0.5 * (options.width - 1), 0.5 * (options.height - 1),
                                           static_cast<unsigned>(options.width),
                                           static_cast<unsigned>(options.height));
  detector.setPoseEstimation(camera, options.marker_side_m);
  PoseErrors errors;
  for (const test::Scene& scene : scenes()) {
    detector.detect(toVisp(scene.image));
    errors.markers += static_cast<int>(scene.markers.size());
    for (const test::SceneMarker& truth : scene.markers) {
      for (const MarkerDetection& d : detector.detections()) {
        if (d.id != truth.id || !d.cMo) continue;
        const vpTranslationVector t = d.cMo->getTranslationVector();
        const double error = std::sqrt(std::pow(t[0] - truth.t[0], 2) +
                                       std::pow(t[1] - truth.t[1], 2) +
                                       std::pow(t[2] - truth.t[2], 2));
        errors.translation_fraction.push_back(error / cv::norm(truth.t));
      }
    }
  }
  return errors;
}

TEST(PoseAccuracy, RobustDetectorMedianTranslationErrorIsAtMostOnePercentOfDistance) {
  RobustMarkerDetectorParams params;
  params.dictionary = *predefinedDictionary("4X4_50");
  params.side_range_px = {256 * 0.1 / 1.6, 256 * 0.1 / 0.8};  // a over the scene's depths
  RobustMarkerDetector robust(params);
  const PoseErrors errors = measure(robust);
  // Recall is the detector's own test; here enough poses for a meaningful median.
  ASSERT_GE(errors.translation_fraction.size(), 20u)
      << errors.translation_fraction.size() << " of " << errors.markers;
  const double m = median(errors.translation_fraction);
  std::printf("robust: %zu/%d markers with pose, median translation error %.3f%% of distance\n",
              errors.translation_fraction.size(), errors.markers, 100.0 * m);
  RecordProperty("median_translation_error_percent", std::to_string(100.0 * m));
  EXPECT_LE(m, 0.01);
}

TEST(PoseAccuracy, TrueCornersWithQuarterPixelNoiseGiveAtMostOnePercentMedianError) {
  // The pose stage alone, at the corner accuracy the robust detector is held to (0.25 px).
  const test::SceneOptions options;
  const CameraModel camera = pinholeCamera(options.focal_px, options.focal_px,
                                           0.5 * (options.width - 1), 0.5 * (options.height - 1));
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0.0, 0.25);
  std::vector<double> errors;
  for (const test::Scene& scene : scenes()) {
    for (const test::SceneMarker& truth : scene.markers) {
      std::array<vpImagePoint, 4> corners;
      for (size_t k = 0; k < 4; ++k)
        corners[k] = vpImagePoint(truth.corners[k].y + noise(rng), truth.corners[k].x + noise(rng));
      const auto pose = estimateMarkerPose(corners, options.marker_side_m, camera);
      ASSERT_TRUE(pose) << pose.error().message;
      const vpTranslationVector t = pose->cMo.getTranslationVector();
      errors.push_back(cv::norm(cv::Vec3d(t[0], t[1], t[2]) - truth.t) / cv::norm(truth.t));
    }
  }
  const double m = median(errors);
  std::printf("true corners + 0.25 px noise: median translation error %.3f%% of distance\n",
              100.0 * m);
  EXPECT_LE(m, 0.01);
}

}  // namespace
}  // namespace airground::perception
