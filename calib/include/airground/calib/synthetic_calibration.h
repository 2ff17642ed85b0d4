#pragma once
// Calibration data with known truth: image sets of a planar target seen by a distorted
// camera, and body/target pose pairs for hand-eye calibration, both with controlled noise.

#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/calib/calibration_pattern.h"
#include "airground/calib/calibration_target_renderer.h"
#include "airground/calib/pinhole_camera.h"

namespace airground::calib {

/// The reference synthetic camera: 640 × 480, fx 600, fy 596, (322.5, 238.5), k1 = -0.12.
/// One radial coefficient, so that ViSP's and OpenCV's models can both represent it.
PinholeCamera referenceSyntheticCamera();

struct SyntheticIntrinsicsParams {
  PinholeCamera camera = referenceSyntheticCamera();
  PatternSpec pattern = {PatternKind::chessboard, 11, 8, 0.025, 0.0, "DICT_4X4_50"};
  int views = 20;
  double corner_noise_px = 0.3;     ///< σ per image axis of the offset of every point
  TargetRenderParams render;
  TargetPoseSamplingParams poses;
};

struct SyntheticIntrinsics {
  PinholeCamera camera;
  PatternSpec pattern;
  std::vector<vpHomogeneousMatrix> cTo;             ///< one per view
  std::vector<cv::Mat> images;                      ///< 8-bit grey
  std::vector<std::vector<cv::Point2d>> points_px;  ///< where each point was drawn (noise included)
};

/// Renders params.views views; errors if the poses cannot be placed in the image.
Result<SyntheticIntrinsics> makeSyntheticIntrinsics(const SyntheticIntrinsicsParams& params,
                                                    std::mt19937_64& rng);

/// How the synthetic body moves between pairs.
enum class SyntheticMotion {
  general,           ///< roll, pitch and yaw all vary: BTC is determined
  pure_translation,  ///< constant attitude: BTC's rotation is not determined
  yaw_only,          ///< level flight, rotations about one axis: BTC's z is not determined
};
Result<SyntheticMotion> parseSyntheticMotion(const std::string& name);

struct SyntheticPosePairsParams {
  int pairs = 10;
  vpHomogeneousMatrix bTc;           ///< truth; default: the downward camera of body frame B
  vpHomogeneousMatrix iTo;           ///< target on the floor, in I
  SyntheticMotion motion = SyntheticMotion::general;
  double min_height_m = 0.9;         ///< camera above the target
  double max_height_m = 1.4;
  double horizontal_spread_m = 0.15;
  double max_tilt_deg = 40.0;        ///< roll and pitch (the body tilted by hand)
  /// Yaw range (±). Relative rotations near 180° break the Tsai, Horaud and Daniilidis
  /// parameterisations OpenCV uses (ViSP's and Park's are fine), so keep them apart.
  double max_yaw_deg = 60.0;
  double translation_noise_m = 0.0;  ///< σ per axis, on ITB and on CTO
  double rotation_noise_deg = 0.0;   ///< σ per axis of the rotation vector, on ITB and CTO
  SyntheticPosePairsParams();
};

struct SyntheticPosePair {
  vpHomogeneousMatrix iTb;  ///< noisy, as motion capture gives it
  vpHomogeneousMatrix cTo;  ///< noisy, as the target's pose estimate gives it
  vpHomogeneousMatrix iTb_true;
  vpHomogeneousMatrix cTo_true;
};

std::vector<SyntheticPosePair> makeSyntheticPosePairs(const SyntheticPosePairsParams& params,
                                                      std::mt19937_64& rng);

/// pose · exp(noise): Gaussian translation (σ per axis, metres) and rotation vector
/// (σ per axis, radians), applied in the pose's own frame.
vpHomogeneousMatrix perturbPose(const vpHomogeneousMatrix& pose, double translation_sigma,
                                double rotation_sigma, std::mt19937_64& rng);

}  // namespace airground::calib
