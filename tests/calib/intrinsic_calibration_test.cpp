#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

#include "airground/calib/intrinsic_calibration.h"
#include "airground/calib/synthetic_calibration.h"

namespace airground::calib {

// gtest prints each parameter in the test's name and in its failures: the model by its name,
// not its bytes. Static, and outside the unnamed namespace, so that argument-dependent lookup
// finds it.
static void PrintTo(CameraModelKind model, std::ostream* os) { *os << (model == CameraModelKind::visp ? "visp" : "opencv"); }

namespace {

constexpr double kCornerNoisePx = 0.3;  // SyntheticIntrinsicsParams' default, the figure

using AccuracyCase = std::tuple<std::uint64_t, CameraModelKind>;

/// The acceptance, for each seed and model on its own (it holds for every seed, not
/// on average): 20 chessboard views rendered through the dataset renderer with 0.3 px of
/// corner noise, detected like real images and calibrated once; one test checks every
/// figure of that calibration, each with its own expectation naming the figure (a test
/// per figure would render and calibrate the same set once per figure, one process each).
class IntrinsicAccuracy : public ::testing::TestWithParam<AccuracyCase> {};

TEST_P(IntrinsicAccuracy, MeetsEveryFigure) {
  const auto [seed, model] = GetParam();
  std::mt19937_64 rng(seed);
  auto truth = makeSyntheticIntrinsics(SyntheticIntrinsicsParams{}, rng);
  ASSERT_TRUE(truth.ok()) << truth.error().message;
  std::vector<CalibrationView> views;
  for (size_t v = 0; v < truth->images.size(); ++v) {
    CalibrationView view{"view" + std::to_string(v), detectPattern(truth->images[v], truth->pattern)};
    EXPECT_TRUE(view.observation.found) << "figure: every view detected; view " << v << ": " << view.observation.reason;
    if (view.observation.found) views.push_back(view);
  }
  EXPECT_EQ(views.size(), 20u) << "figure: all 20 of the 20 synthetic views detected";

  const auto result = calibrateIntrinsics(model, views, truth->camera.image_size);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const cv::Matx33d& K = result->camera.K;
  const cv::Matx33d& T = truth->camera.K;
  // The measured figures, for the record (the expectations below assert the bounds).
  std::printf("seed %llu %-6s views %zu: fx %+.4f %%, fy %+.4f %%, principal point %.3f px, global RMS %.4f px\n",
              static_cast<unsigned long long>(seed), cameraModelKindName(model).c_str(), views.size(),
              100.0 * (K(0, 0) / T(0, 0) - 1.0), 100.0 * (K(1, 1) / T(1, 1) - 1.0),
              std::hypot(K(0, 2) - T(0, 2), K(1, 2) - T(1, 2)), result->rms_px);

  EXPECT_LE(std::abs(K(0, 0) / T(0, 0) - 1.0), 0.002)
      << "figure: focal length within 0.2%: fx " << K(0, 0) << ", truth " << T(0, 0);
  EXPECT_LE(std::abs(K(1, 1) / T(1, 1) - 1.0), 0.002)
      << "figure: focal length within 0.2%: fy " << K(1, 1) << ", truth " << T(1, 1);
  EXPECT_LE(std::hypot(K(0, 2) - T(0, 2), K(1, 2) - T(1, 2)), 1.0)
      << "figure: principal point within 1 px: (" << K(0, 2) << ", " << K(1, 2) << "), truth (" << T(0, 2) << ", "
      << T(1, 2) << ")";
  // σ per axis: the expected RMS of a 2-D residual is σ·√2.
  const double expected_rms = kCornerNoisePx * std::sqrt(2.0);
  EXPECT_NEAR(result->rms_px, expected_rms, 0.2 * expected_rms)
      << "figure: global RMS within 20% of the injected noise (σ·√2 = " << expected_rms << " px)";

  // The reported deviations are honest: 40 comparisons (5 seeds, 2 models, 4 parameters), so
  // the bound is 4σ rather than 3σ (which a correct estimator misses once in 370 draws).
  const double truths[] = {T(0, 0), T(1, 1), T(0, 2), T(1, 2)};
  const double estimates[] = {K(0, 0), K(1, 1), K(0, 2), K(1, 2)};
  for (size_t i = 0; i < 4; ++i) {
    const ParameterDeviation& p = result->parameters[i];
    EXPECT_GT(p.std_dev, 0.0) << "figure: reported standard deviation of " << p.name << " is positive";
    EXPECT_LT(std::abs(estimates[i] - truths[i]), 4.0 * p.std_dev)
        << "figure: " << p.name << " error within 4 reported standard deviations (" << p.std_dev << ")";
  }
}

std::string accuracyCaseName(const ::testing::TestParamInfo<AccuracyCase>& info) {
  std::string model = cameraModelKindName(std::get<1>(info.param));
  model[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(model[0])));
  return "Seed" + std::to_string(std::get<0>(info.param)) + model + "Model";
}

INSTANTIATE_TEST_SUITE_P(, IntrinsicAccuracy,
                         ::testing::Combine(::testing::Values<std::uint64_t>(1, 2, 3, 4, 5),
                                            ::testing::Values(CameraModelKind::visp, CameraModelKind::opencv)),
                         accuracyCaseName);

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
