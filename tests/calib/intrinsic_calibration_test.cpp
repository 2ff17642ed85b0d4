#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "airground/calib/intrinsic_calibration.h"
#include "airground/calib/synthetic_calibration.h"

namespace airground::calib {
namespace {

/// 20 rendered chessboard views with 0.3 px corner noise, detected like real images.
struct NoisyChessboardSet {
  SyntheticIntrinsics truth;
  std::vector<CalibrationView> views;
  NoisyChessboardSet() {
    std::mt19937_64 rng(2026);
    SyntheticIntrinsicsParams params;
    truth = makeSyntheticIntrinsics(params, rng).value();
    for (size_t v = 0; v < truth.images.size(); ++v) {
      CalibrationView view{"view" + std::to_string(v), detectPattern(truth.images[v], truth.pattern)};
      if (view.observation.found) views.push_back(view);
    }
  }
};

const NoisyChessboardSet& noisySet() {
  static const NoisyChessboardSet set;
  return set;
}

/// One calibration per model of the shared set (ViSP's takes seconds).
const Result<IntrinsicCalibration>& calibrated(CameraModelKind model) {
  static const Result<IntrinsicCalibration> visp =
      calibrateIntrinsics(CameraModelKind::visp, noisySet().views, noisySet().truth.camera.image_size);
  static const Result<IntrinsicCalibration> opencv =
      calibrateIntrinsics(CameraModelKind::opencv, noisySet().views, noisySet().truth.camera.image_size);
  return model == CameraModelKind::visp ? visp : opencv;
}

class IntrinsicAccuracy : public ::testing::TestWithParam<CameraModelKind> {};

TEST_P(IntrinsicAccuracy, ResidualRmsMatchesInjectedCornerNoise) {
  const NoisyChessboardSet& set = noisySet();
  ASSERT_EQ(set.views.size(), 20u);
  const auto& result = calibrated(GetParam());
  ASSERT_TRUE(result.ok()) << result.error().message;
  // σ = 0.3 px per axis: the expected RMS of a 2-D residual is σ·√2.
  const double expected = 0.3 * std::sqrt(2.0);
  EXPECT_NEAR(result->rms_px, expected, 0.2 * expected);
}

TEST_P(IntrinsicAccuracy, FocalAndPrincipalPointErrorsWithinThreeReportedStdDeviations) {
  const NoisyChessboardSet& set = noisySet();
  const auto& result = calibrated(GetParam());
  ASSERT_TRUE(result.ok()) << result.error().message;
  const cv::Matx33d& K = result->camera.K;
  const cv::Matx33d& T = set.truth.camera.K;
  const double truth[] = {T(0, 0), T(1, 1), T(0, 2), T(1, 2)};
  const double estimate[] = {K(0, 0), K(1, 1), K(0, 2), K(1, 2)};
  for (int i = 0; i < 4; ++i) {
    const ParameterDeviation& p = result->parameters[static_cast<size_t>(i)];
    EXPECT_GT(p.std_dev, 0.0) << p.name;
    EXPECT_LT(std::abs(estimate[i] - truth[i]), 3.0 * p.std_dev) << p.name;
  }
  EXPECT_LT(std::abs(K(0, 0) / T(0, 0) - 1.0), 0.002);  // the focal-length bound
}

INSTANTIATE_TEST_SUITE_P(BothModels, IntrinsicAccuracy,
                         ::testing::Values(CameraModelKind::visp, CameraModelKind::opencv));

TEST(IntrinsicCalibration, RefusesFewerViewsThanNeeded) {
  const NoisyChessboardSet& set = noisySet();
  const std::vector<CalibrationView> two(set.views.begin(), set.views.begin() + 2);
  auto result = calibrateIntrinsics(CameraModelKind::opencv, two, set.truth.camera.image_size);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("fewer views than needed"), std::string::npos);
}

TEST(IntrinsicCalibration, NamesAViewWithShiftedCornersAsOutlier) {
  std::vector<CalibrationView> views = noisySet().views;
  std::mt19937_64 rng(3);
  std::normal_distribution<float> big(0.0f, 3.0f);
  for (cv::Point2f& p : views[4].observation.image_points) p += cv::Point2f(big(rng), big(rng));
  auto result = calibrateIntrinsics(CameraModelKind::opencv, views, noisySet().truth.camera.image_size);
  ASSERT_TRUE(result.ok());
  for (size_t v = 0; v < views.size(); ++v) EXPECT_EQ(result->views[v].outlier, v == 4) << v;
  EXPECT_EQ(withoutOutliers(views, *result).size(), views.size() - 1);
}

TEST(IntrinsicCalibration, ReportsImageRegionsWithoutPoints) {
  CalibrationView view;
  view.observation.image_points = {{10, 10}, {630, 470}, {320, 240}};
  const auto empty = uncoveredRegions({view}, {640, 480});
  EXPECT_EQ(empty, (std::vector<std::string>{"top", "top-right", "left", "right", "bottom-left", "bottom"}));
}

}  // namespace
}  // namespace airground::calib
