#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "airground/calib/hand_eye_calibration.h"
#include "airground/calib/synthetic_calibration.h"

namespace airground::calib {
namespace {

std::vector<HandEyePair> pairsOf(const std::vector<SyntheticPosePair>& synthetic) {
  std::vector<HandEyePair> pairs;
  for (size_t i = 0; i < synthetic.size(); ++i) {
    pairs.push_back({"pair " + std::to_string(i), synthetic[i].iTb, synthetic[i].cTo});
  }
  return pairs;
}

TEST(HandEyeCalibration, RecoversBtcFromNoiselessPairs) {
  SyntheticPosePairsParams params;
  std::mt19937_64 rng(11);
  const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_LT(translationDistance(result->bTc, params.bTc), 1e-4);
  EXPECT_LT(rotationAngleDeg(result->bTc, params.bTc), 0.01);
  EXPECT_TRUE(result->degeneracies.empty());
  EXPECT_LT(result->rms_translation_m, 1e-6);
}

TEST(HandEyeCalibration, RmsErrorOverNoisySetsWithinThreeMillimetresAndThreeTenthsOfADegree) {
  // 1 mm / 0.1° per axis on both ITB and CTO. One set of 10 pairs is a random draw, so
  // the bound is checked on the RMS error over 20 sets.
  SyntheticPosePairsParams params;
  params.translation_noise_m = 0.001;
  params.rotation_noise_deg = 0.1;
  std::mt19937_64 rng(12);
  double sum_t = 0.0, sum_r = 0.0;
  constexpr int sets = 20;
  for (int s = 0; s < sets; ++s) {
    const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
    ASSERT_TRUE(result.ok()) << result.error().message;
    sum_t += std::pow(translationDistance(result->bTc, params.bTc), 2);
    sum_r += std::pow(rotationAngleDeg(result->bTc, params.bTc), 2);
  }
  EXPECT_LT(std::sqrt(sum_t / sets), 0.003);
  EXPECT_LT(std::sqrt(sum_r / sets), 0.3);
}

TEST(HandEyeCalibration, OpenCvMethodsAgreeWithVispOnNoiselessPairs) {
  SyntheticPosePairsParams params;
  std::mt19937_64 rng(13);
  const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->cross_checks.size(), 4u);
  for (const HandEyeCrossCheck& check : result->cross_checks) {
    EXPECT_LT(check.translation_diff_m, 1e-4) << check.method;
    EXPECT_LT(check.rotation_diff_deg, 0.01) << check.method;
  }
}

TEST(HandEyeCalibration, ReportsPureTranslationAsDegenerate) {
  SyntheticPosePairsParams params;
  params.motion = SyntheticMotion::pure_translation;
  std::mt19937_64 rng(14);
  const auto problems = motionDegeneracies(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("pure translation"), std::string::npos);
}

TEST(HandEyeCalibration, ReportsYawOnlyMotionAsDegenerate) {
  SyntheticPosePairsParams params;
  params.motion = SyntheticMotion::yaw_only;
  std::mt19937_64 rng(15);
  const auto problems = motionDegeneracies(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("one axis"), std::string::npos);
}

TEST(HandEyeCalibration, RefusesFewerPairsThanNeeded) {
  SyntheticPosePairsParams params;
  params.pairs = 2;
  std::mt19937_64 rng(16);
  const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("fewer pose pairs than needed"), std::string::npos);
}

TEST(HandEyeCalibration, NamesThePairWithTheLargestResidual) {
  SyntheticPosePairsParams params;
  std::mt19937_64 rng(17);
  auto pairs = pairsOf(makeSyntheticPosePairs(params, rng));
  pairs[6].iTb = pairs[6].iTb * vpHomogeneousMatrix(0.02, 0.0, 0.0, 0.0, 0.0, 0.0);
  const auto result = calibrateHandEye(pairs);
  ASSERT_TRUE(result.ok());
  size_t worst = 0;
  for (size_t i = 0; i < result->residuals.size(); ++i) {
    if (result->residuals[i].translation_m > result->residuals[worst].translation_m) worst = i;
  }
  EXPECT_EQ(result->residuals[worst].name, "pair 6");
}

}  // namespace
}  // namespace airground::calib
