#include "airground/calib/synthetic_calibration.h"

#include <cmath>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>

namespace airground::calib {

PinholeCamera referenceSyntheticCamera() {
  PinholeCamera camera;
  camera.K = cv::Matx33d(600.0, 0.0, 322.5, 0.0, 596.0, 238.5, 0.0, 0.0, 1.0);
  camera.distortion = {-0.12, 0.0, 0.0, 0.0, 0.0};
  camera.image_size = {640, 480};
  return camera;
}

Result<SyntheticIntrinsics> makeSyntheticIntrinsics(const SyntheticIntrinsicsParams& params,
                                                    std::mt19937_64& rng) {
  if (Status valid = validatePattern(params.pattern); !valid) return valid.error();
  SyntheticIntrinsics set;
  set.camera = params.camera;
  set.pattern = params.pattern;
  set.cTo = sampleTargetPoses(params.pattern, params.camera, params.views, rng, params.poses);
  if (static_cast<int>(set.cTo.size()) < params.views) {
    return makeError("synthetic views: could only place " + std::to_string(set.cTo.size()) + " of " +
                     std::to_string(params.views) + " target poses inside the image");
  }
  const CalibrationTargetRenderer renderer(params.pattern, params.camera, params.render);
  const std::vector<cv::Point3f> points = patternPoints(params.pattern);
  std::normal_distribution<double> noise(0.0, params.corner_noise_px);
  for (const vpHomogeneousMatrix& cTo : set.cTo) {
    std::vector<cv::Point2d> offsets;
    if (params.corner_noise_px > 0.0) {
      for (size_t k = 0; k < points.size(); ++k) offsets.emplace_back(noise(rng), noise(rng));
    }
    std::vector<cv::Point2d> drawn = params.camera.project(points, cTo);
    for (size_t k = 0; k < offsets.size(); ++k) drawn[k] += offsets[k];
    set.images.push_back(renderer.render(cTo, offsets, rng));
    set.points_px.push_back(std::move(drawn));
  }
  return set;
}

Result<SyntheticMotion> parseSyntheticMotion(const std::string& name) {
  if (name == "general") return SyntheticMotion::general;
  if (name == "translation") return SyntheticMotion::pure_translation;
  if (name == "yaw") return SyntheticMotion::yaw_only;
  return makeError("--motion: '" + name + "' is not one of general, translation, yaw");
}

SyntheticPosePairsParams::SyntheticPosePairsParams() {
  // Camera looking straight down from under the body: x_C = -y_B, y_C = -x_B, z_C = -z_B,
  // a few degrees off and offset from the body's origin, as a real mount is.
  const vpRotationMatrix down{0, -1, 0, -1, 0, 0, 0, 0, -1};
  const vpRotationMatrix mount_error(vpRxyzVector(vpMath::rad(2.0), vpMath::rad(-3.0), vpMath::rad(1.5)));
  bTc = vpHomogeneousMatrix(vpTranslationVector(0.08, -0.02, -0.06), down * mount_error);
  // Target on the floor, seen from above: its z (into the board) points down.
  iTo = vpHomogeneousMatrix(vpTranslationVector(0.5, 0.3, 0.0), vpRotationMatrix{1, 0, 0, 0, -1, 0, 0, 0, -1});
}

vpHomogeneousMatrix perturbPose(const vpHomogeneousMatrix& pose, double translation_sigma,
                                double rotation_sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double tx = translation_sigma * unit(rng), ty = translation_sigma * unit(rng),
               tz = translation_sigma * unit(rng);
  const double rx = rotation_sigma * unit(rng), ry = rotation_sigma * unit(rng),
               rz = rotation_sigma * unit(rng);
  return pose * vpHomogeneousMatrix(tx, ty, tz, rx, ry, rz);
}

std::vector<SyntheticPosePair> makeSyntheticPosePairs(const SyntheticPosePairsParams& params,
                                                      std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const vpHomogeneousMatrix cTb = params.bTc.inverse();
  const double tilt = vpMath::rad(params.max_tilt_deg);
  std::vector<SyntheticPosePair> pairs;
  for (int i = 0; i < params.pairs; ++i) {
    double roll = 0.0, pitch = 0.0, yaw = 0.0;
    switch (params.motion) {
      case SyntheticMotion::general:
        roll = uniform(-tilt, tilt);
        pitch = uniform(-tilt, tilt);
        yaw = uniform(-vpMath::rad(params.max_yaw_deg), vpMath::rad(params.max_yaw_deg));
        break;
      case SyntheticMotion::pure_translation: break;
      case SyntheticMotion::yaw_only:
        yaw = uniform(-vpMath::rad(params.max_yaw_deg), vpMath::rad(params.max_yaw_deg));
        break;
    }
    const vpRotationMatrix iRb(vpRxyzVector(roll, pitch, yaw));
    // Place the camera above the target, then the body from the camera.
    const vpTranslationVector o = params.iTo.getTranslationVector();
    const vpTranslationVector camera_position(
        o[0] + uniform(-params.horizontal_spread_m, params.horizontal_spread_m),
        o[1] + uniform(-params.horizontal_spread_m, params.horizontal_spread_m),
        o[2] + uniform(params.min_height_m, params.max_height_m));
    const vpRotationMatrix iRc = iRb * params.bTc.getRotationMatrix();
    const vpHomogeneousMatrix iTc(camera_position, iRc);
    SyntheticPosePair pair;
    pair.iTb_true = iTc * cTb;
    pair.cTo_true = iTc.inverse() * params.iTo;
    const double rotation_sigma = vpMath::rad(params.rotation_noise_deg);
    pair.iTb = perturbPose(pair.iTb_true, params.translation_noise_m, rotation_sigma, rng);
    pair.cTo = perturbPose(pair.cTo_true, params.translation_noise_m, rotation_sigma, rng);
    pairs.push_back(pair);
  }
  return pairs;
}

}  // namespace airground::calib
