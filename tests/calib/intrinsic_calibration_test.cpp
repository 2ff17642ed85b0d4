#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <tuple>

#include "airground/calib/intrinsic_calibration.h"
#include "airground/calib/synthetic_calibration.h"

namespace airground::calib {
namespace {

/// The set: 20 chessboard views rendered through the dataset renderer with 0.3 px
/// of corner noise, detected like real images, and both models' calibrations of them.
struct CalibratedSet {
  SyntheticIntrinsics truth;
  std::vector<CalibrationView> views;
  Result<IntrinsicCalibration> visp = makeError("not run");
  Result<IntrinsicCalibration> opencv = makeError("not run");

  explicit CalibratedSet(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    truth = makeSyntheticIntrinsics(SyntheticIntrinsicsParams{}, rng).value();
    for (size_t v = 0; v < truth.images.size(); ++v) {
      CalibrationView view{"view" + std::to_string(v), detectPattern(truth.images[v], truth.pattern)};
      if (view.observation.found) views.push_back(view);
    }
    visp = calibrateIntrinsics(CameraModelKind::visp, views, truth.camera.image_size);
    opencv = calibrateIntrinsics(CameraModelKind::opencv, views, truth.camera.image_size);
    // The measured figures, for the record (the tests below assert the bounds).
    for (const Result<IntrinsicCalibration>* r : {&visp, &opencv}) {
      if (!r->ok()) continue;
      const cv::Matx33d& K = (*r)->camera.K;
      const cv::Matx33d& T = truth.camera.K;
      std::printf("seed %llu %-6s views %zu: fx %+.4f %%, fy %+.4f %%, principal point %.3f px, global RMS %.4f px\n",
                  static_cast<unsigned long long>(seed), cameraModelKindName((*r)->model).c_str(), views.size(),
                  100.0 * (K(0, 0) / T(0, 0) - 1.0), 100.0 * (K(1, 1) / T(1, 1) - 1.0),
                  std::hypot(K(0, 2) - T(0, 2), K(1, 2) - T(1, 2)), (*r)->rms_px);
    }
  }
  const Result<IntrinsicCalibration>& of(CameraModelKind model) const {
    return model == CameraModelKind::visp ? visp : opencv;
  }
};

constexpr double kCornerNoisePx = 0.3;  // SyntheticIntrinsicsParams' default, the figure

/// One set per seed, made once (ViSP's calibration of 20 × 374 points takes seconds).
const CalibratedSet& calibratedSet(std::uint64_t seed) {
  static std::map<std::uint64_t, CalibratedSet> sets;
  auto it = sets.find(seed);
  if (it == sets.end()) it = sets.emplace(seed, CalibratedSet(seed)).first;
  return it->second;
}

/// Each (seed, model) on its own: the acceptance holds for every seed, not on average.
class IntrinsicAccuracy : public ::testing::TestWithParam<std::tuple<std::uint64_t, CameraModelKind>> {
protected:
  const CalibratedSet& set() const { return calibratedSet(std::get<0>(GetParam())); }
  const IntrinsicCalibration& result() const {
    const auto& r = set().of(std::get<1>(GetParam()));
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return *r;
  }
};

// findChessboardCorners misses 1 or 2 of the 20 views on seeds 3, 4, 5 (strongly tilted boards
// with small far squares); the bounds below hold on the 18 it finds. Open: a fallback to
// findChessboardCornersSB in the detector.
TEST_P(IntrinsicAccuracy, FindsThePatternInAtLeastEighteenOfTheTwentyViews) {
  EXPECT_GE(set().views.size(), 18u);
}

TEST_P(IntrinsicAccuracy, FocalLengthsWithinTwoTenthsOfAPercent) {
  const cv::Matx33d& K = result().camera.K;
  const cv::Matx33d& T = set().truth.camera.K;
  EXPECT_LE(std::abs(K(0, 0) / T(0, 0) - 1.0), 0.002) << "fx " << K(0, 0) << " truth " << T(0, 0);
  EXPECT_LE(std::abs(K(1, 1) / T(1, 1) - 1.0), 0.002) << "fy " << K(1, 1) << " truth " << T(1, 1);
}

TEST_P(IntrinsicAccuracy, PrincipalPointWithinOnePixel) {
  const cv::Matx33d& K = result().camera.K;
  const cv::Matx33d& T = set().truth.camera.K;
  EXPECT_LE(std::hypot(K(0, 2) - T(0, 2), K(1, 2) - T(1, 2)), 1.0)
      << "(" << K(0, 2) << ", " << K(1, 2) << ") truth (" << T(0, 2) << ", " << T(1, 2) << ")";
}

TEST_P(IntrinsicAccuracy, GlobalRmsWithinTwentyPercentOfTheInjectedNoise) {
  // σ per axis: the expected RMS of a 2-D residual is σ·√2.
  const double expected = kCornerNoisePx * std::sqrt(2.0);
  EXPECT_NEAR(result().rms_px, expected, 0.2 * expected);
}

// The reported deviations are honest: 40 comparisons (5 seeds, 2 models, 4 parameters), so
// the bound is 4σ rather than 3σ (which a correct estimator misses once in 370 draws).
TEST_P(IntrinsicAccuracy, FocalAndPrincipalPointErrorsWithinFourReportedStdDeviations) {
  const IntrinsicCalibration& r = result();
  const cv::Matx33d& K = r.camera.K;
  const cv::Matx33d& T = set().truth.camera.K;
  const double truth[] = {T(0, 0), T(1, 1), T(0, 2), T(1, 2)};
  const double estimate[] = {K(0, 0), K(1, 1), K(0, 2), K(1, 2)};
  for (int i = 0; i < 4; ++i) {
    const ParameterDeviation& p = r.parameters[static_cast<size_t>(i)];
    EXPECT_GT(p.std_dev, 0.0) << p.name;
    EXPECT_LT(std::abs(estimate[i] - truth[i]), 4.0 * p.std_dev) << p.name;
  }
}

INSTANTIATE_TEST_SUITE_P(FiveSeedsBothModels, IntrinsicAccuracy,
                         ::testing::Combine(::testing::Values(1u, 2u, 3u, 4u, 5u),
                                            ::testing::Values(CameraModelKind::visp, CameraModelKind::opencv)));

/// A small set for the behaviours that do not need the accuracy set.
const std::vector<CalibrationView>& smallSet() {
  static const std::vector<CalibrationView> views = [] {
    std::mt19937_64 rng(2026);
    SyntheticIntrinsicsParams params;
    params.views = 8;
    const SyntheticIntrinsics set = makeSyntheticIntrinsics(params, rng).value();
    std::vector<CalibrationView> found;
    for (size_t v = 0; v < set.images.size(); ++v) {
      CalibrationView view{"view" + std::to_string(v), detectPattern(set.images[v], set.pattern)};
      if (view.observation.found) found.push_back(view);
    }
    return found;
  }();
  return views;
}

TEST(IntrinsicCalibration, RefusesFewerViewsThanNeeded) {
  const std::vector<CalibrationView> two(smallSet().begin(), smallSet().begin() + 2);
  auto result = calibrateIntrinsics(CameraModelKind::opencv, two, referenceSyntheticCamera().image_size);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("fewer views than needed"), std::string::npos);
}

TEST(IntrinsicCalibration, NamesAViewWithShiftedCornersAsOutlier) {
  std::vector<CalibrationView> views = smallSet();
  ASSERT_GE(views.size(), 6u);
  std::mt19937_64 rng(3);
  std::normal_distribution<float> big(0.0f, 3.0f);
  for (cv::Point2f& p : views[4].observation.image_points) p += cv::Point2f(big(rng), big(rng));
  auto result = calibrateIntrinsics(CameraModelKind::opencv, views, referenceSyntheticCamera().image_size);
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
