#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

/// The sets: 10 pairs of general (well-conditioned) motion, one set per seed; the
/// bounds hold for each seed, not on average.
class HandEyeAccuracy : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(HandEyeAccuracy, NoiselessPairsGiveBtcWithinATenthOfAMillimetreAndAHundredthOfADegree) {
  SyntheticPosePairsParams params;
  std::mt19937_64 rng(GetParam());
  const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_TRUE(result.ok()) << result.error().message;
  std::printf("seed %llu noiseless: BTC error %.6f mm, %.6f deg\n", static_cast<unsigned long long>(GetParam()),
              1000.0 * translationDistance(result->bTc, params.bTc), rotationAngleDeg(result->bTc, params.bTc));
  EXPECT_LE(translationDistance(result->bTc, params.bTc), 1e-4);
  EXPECT_LE(rotationAngleDeg(result->bTc, params.bTc), 0.01);
  EXPECT_TRUE(result->degeneracies.empty());
  EXPECT_LT(result->rms_translation_m, 1e-6);
}

TEST_P(HandEyeAccuracy, NoisyPairsGiveBtcWithinThreeMillimetresAndThreeTenthsOfADegree) {
  // 1 mm / 0.1° per axis on both ITB and CTO.
  SyntheticPosePairsParams params;
  params.translation_noise_m = 0.001;
  params.rotation_noise_deg = 0.1;
  std::mt19937_64 rng(GetParam());
  const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_TRUE(result.ok()) << result.error().message;
  std::printf("seed %llu 1 mm / 0.1 deg: BTC error %.3f mm, %.4f deg\n", static_cast<unsigned long long>(GetParam()),
              1000.0 * translationDistance(result->bTc, params.bTc), rotationAngleDeg(result->bTc, params.bTc));
  EXPECT_LE(translationDistance(result->bTc, params.bTc), 0.003);
  EXPECT_LE(rotationAngleDeg(result->bTc, params.bTc), 0.3);
  EXPECT_TRUE(result->degeneracies.empty());
}

INSTANTIATE_TEST_SUITE_P(FiveSeeds, HandEyeAccuracy, ::testing::Values(1u, 2u, 3u, 4u, 5u));

TEST(HandEyeCalibration, EveryOpenCvMethodAgreesWithVispOnNoiselessGeneralPairs) {
  // Relative rotations kept below OpenCV 4.6's quaternion-sign limit (kOpenCvQuaternionSignLimitDeg).
  SyntheticPosePairsParams params;
  params.max_relative_rotation_deg = 110.0;
  std::mt19937_64 rng(13);
  for (int set = 0; set < 10; ++set) {
    const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result->wide_motions, 0);
    ASSERT_EQ(result->cross_checks.size(), 4u);
    for (const HandEyeCrossCheck& check : result->cross_checks) {
      EXPECT_LT(check.translation_diff_m, 1e-6) << check.method << " set " << set;
      EXPECT_LT(check.rotation_diff_deg, 1e-4) << check.method << " set " << set;
      EXPECT_TRUE(check.agrees) << check.method;
      EXPECT_TRUE(check.note.empty()) << check.method;
    }
  }
}

TEST(HandEyeCalibration, GeneralMotionKeepsEveryRelativeRotationBelowTheLimit) {
  SyntheticPosePairsParams params;
  params.max_relative_rotation_deg = 110.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    const auto pairs = makeSyntheticPosePairs(params, rng);
    ASSERT_EQ(static_cast<int>(pairs.size()), params.pairs);
    for (size_t i = 0; i < pairs.size(); ++i) {
      for (size_t j = i + 1; j < pairs.size(); ++j) {
        EXPECT_LT(rotationAngleDeg(pairs[i].iTb_true, pairs[j].iTb_true), params.max_relative_rotation_deg);
      }
    }
  }
}

TEST(HandEyeCalibration, ExplainsOpenCvTsaiDisagreeingOnAWideRelativeMotion) {
  // Seed 1 has one relative rotation of 121° (of 45): OpenCV 4.6's Tsai fails there (746 mm off).
  SyntheticPosePairsParams params;
  std::mt19937_64 rng(1);
  const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)));
  ASSERT_TRUE(result.ok());
  EXPECT_GT(result->wide_motions, 0);
  ASSERT_EQ(result->cross_checks[0].method, "opencv-tsai");
  EXPECT_FALSE(result->cross_checks[0].agrees);
  EXPECT_NE(result->cross_checks[0].note.find("opencv/opencv#24871"), std::string::npos)
      << result->cross_checks[0].note;
  ASSERT_EQ(result->cross_checks[1].method, "opencv-park");
  EXPECT_TRUE(result->cross_checks[1].agrees);
}

TEST(HandEyeCalibration, FlagsACrossCheckBeyondTolerance) {
  SyntheticPosePairsParams params;
  std::mt19937_64 rng(13);
  HandEyeParams strict;
  strict.cross_check_tolerance_m = -1.0;  // nothing can agree
  const auto result = calibrateHandEye(pairsOf(makeSyntheticPosePairs(params, rng)), strict);
  ASSERT_TRUE(result.ok());
  for (const HandEyeCrossCheck& check : result->cross_checks) EXPECT_FALSE(check.agrees) << check.method;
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
