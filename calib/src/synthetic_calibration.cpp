#include "airground/calib/synthetic_calibration.h"

#include "airground/calib/hand_eye_calibration.h"

#include <cmath>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpThetaUVector.h>

namespace airground::calib {

PinholeCamera referenceSyntheticCamera() {
  PinholeCamera camera;
  camera.K = cv::Matx33d(600.0, 0.0, 322.5, 0.0, 596.0, 238.5, 0.0, 0.0, 1.0);
  camera.distortion = {-0.12, 0.0, 0.0, 0.0, 0.0};
  camera.image_size = {640, 480};
  return camera;
}

namespace {

/// True when every point of the outline (the board's edges sampled, as distortion bends
/// them) is in front of the camera and inside the image.
bool outlineInImage(const std::vector<cv::Point3f>& outline, const PinholeCamera& camera,
                    const vpHomogeneousMatrix& cTo) {
  for (const cv::Point3f& p : outline) {
    const vpColVector pc = cTo * vpColVector(std::vector<double>{p.x, p.y, p.z, 1.0});
    if (pc[2] <= 1e-3) return false;
  }
  const double W = camera.image_size.width, H = camera.image_size.height;
  for (const cv::Point2d& px : camera.project(outline, cTo)) {
    if (px.x < 0.0 || px.y < 0.0 || px.x > W - 1 || px.y > H - 1) return false;
  }
  return true;
}

/// The edges of rectangle r sampled at steps + 1 points each, on the plane z = 0.
std::vector<cv::Point3f> sampledOutline(const cv::Rect2d& r, int steps) {
  std::vector<cv::Point3f> outline;
  for (int i = 0; i <= steps; ++i) {
    const double a = static_cast<double>(i) / steps;
    const auto x = static_cast<float>(r.x + a * r.width), y = static_cast<float>(r.y + a * r.height);
    outline.insert(outline.end(), {{x, static_cast<float>(r.y), 0.f},
                                   {x, static_cast<float>(r.y + r.height), 0.f},
                                   {static_cast<float>(r.x), y, 0.f},
                                   {static_cast<float>(r.x + r.width), y, 0.f}});
  }
  return outline;
}

}  // namespace

std::optional<vpHomogeneousMatrix> framedTargetPose(const PatternSpec& spec, const PinholeCamera& camera,
                                                    const vpRotationMatrix& cRo, const cv::Point2d& centre_px,
                                                    double distance_factor, const TargetFraming& framing) {
  const cv::Rect2d e = patternExtent(spec);
  const double m = framing.margin_squares * spec.square_m;
  const std::vector<cv::Point3f> outline = sampledOutline({e.x - m, e.y - m, e.width + 2 * m, e.height + 2 * m}, 8);
  // The corners of every square of the extent (the pattern's spacing), for the size check.
  const cv::Size nodes(static_cast<int>(std::lround(e.width / spec.square_m)) + 1,
                       static_cast<int>(std::lround(e.height / spec.square_m)) + 1);
  std::vector<cv::Point3f> square_corners;
  for (int r = 0; r < nodes.height; ++r) {
    for (int c = 0; c < nodes.width; ++c) {
      square_corners.emplace_back(static_cast<float>(e.x + c * spec.square_m), static_cast<float>(e.y + r * spec.square_m), 0.f);
    }
  }
  const vpColVector centre(std::vector<double>{e.x + 0.5 * e.width, e.y + 0.5 * e.height, 0.0});
  const vpColVector ray(std::vector<double>{(centre_px.x - camera.K(0, 2)) / camera.K(0, 0),
                                            (centre_px.y - camera.K(1, 2)) / camera.K(1, 1), 1.0});
  auto at = [&](double z) {
    const vpColVector t = z * ray - static_cast<vpMatrix>(cRo) * centre;
    return vpHomogeneousMatrix(vpTranslationVector(t[0], t[1], t[2]), cRo);
  };
  // The nearest distance at which the board fits, by bisection (it fits from there on).
  double far = 20.0 * camera.K(0, 0) * e.width / camera.image_size.width, near = 0.0;
  if (!outlineInImage(outline, camera, at(far))) return std::nullopt;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (near + far);
    (outlineInImage(outline, camera, at(mid)) ? far : near) = mid;
  }
  const vpHomogeneousMatrix cTo = at(far * distance_factor);
  if (!outlineInImage(outline, camera, cTo)) return std::nullopt;
  if (smallestGridSpacing(camera.project(square_corners, cTo), nodes) < framing.min_square_px) return std::nullopt;
  return cTo;
}

namespace {

/// A pixel within ± spread / 2 of the image size around the image centre.
cv::Point2d drawCentrePixel(const PinholeCamera& camera, double spread, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = (0.5 + spread * (unit(rng) - 0.5)) * (camera.image_size.width - 1);
  const double w = (0.5 + spread * (unit(rng) - 0.5)) * (camera.image_size.height - 1);
  return {u, w};
}

}  // namespace

std::vector<vpHomogeneousMatrix> sampleTargetPoses(const PatternSpec& spec, const PinholeCamera& camera, int n,
                                                   std::mt19937_64& rng, const TargetPoseSamplingParams& params) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  std::vector<vpHomogeneousMatrix> poses;
  for (int v = 0; v < n; ++v) {
    bool placed = false;
    for (int attempt = 0; attempt < params.max_attempts && !placed; ++attempt) {
      const double phi = uniform(0.0, 2.0 * M_PI);
      const double tilt = vpMath::rad(uniform(0.0, params.max_tilt_deg));
      const double roll = vpMath::rad(uniform(-params.max_roll_deg, params.max_roll_deg));
      const vpRotationMatrix R = vpRotationMatrix(vpThetaUVector(0, 0, roll)) *
                                 vpRotationMatrix(vpThetaUVector(tilt * std::cos(phi), tilt * std::sin(phi), 0));
      const cv::Point2d centre_px = drawCentrePixel(camera, params.centre_spread, rng);
      const double factor = uniform(params.min_distance_factor, params.max_distance_factor);
      const auto cTo = framedTargetPose(spec, camera, R, centre_px, factor, params);
      if (!cTo) continue;
      poses.push_back(*cTo);
      placed = true;
    }
    if (!placed) break;
  }
  return poses;
}

Result<SyntheticIntrinsics> makeSyntheticIntrinsics(const SyntheticIntrinsicsParams& params,
                                                    std::mt19937_64& rng) {
  auto camera = renderableCamera(params.camera);
  if (!camera) return camera.error();
  // The board on the floor at I's origin; the camera is placed by cTo.
  const vpHomogeneousMatrix iTo(vpTranslationVector(0.0, 0.0, 0.0), vpRotationMatrix{1, 0, 0, 0, -1, 0, 0, 0, -1});
  auto scene = ChessboardScene::create(params.pattern, iTo, params.scene);
  if (!scene) return scene.error();
  SyntheticIntrinsics set;
  set.camera = params.camera;
  set.pattern = params.pattern;
  set.cTo = sampleTargetPoses(params.pattern, params.camera, params.views, rng, params.poses);
  if (static_cast<int>(set.cTo.size()) < params.views) {
    return makeError("synthetic views: could only place " + std::to_string(set.cTo.size()) + " of " +
                     std::to_string(params.views) + " target poses inside the image");
  }
  const size_t points = patternPoints(params.pattern).size();
  std::normal_distribution<double> noise(0.0, params.corner_noise_px);
  for (const vpHomogeneousMatrix& cTo : set.cTo) {
    std::vector<cv::Point2d> offsets;
    if (params.corner_noise_px > 0.0) {
      for (size_t k = 0; k < points; ++k) offsets.emplace_back(noise(rng), noise(rng));
    }
    std::vector<cv::Point2d> drawn = scene->project(cTo, *camera);
    for (size_t k = 0; k < offsets.size(); ++k) drawn[k] += offsets[k];
    render::Optics optics = params.optics;
    optics.seed = rng();
    set.images.push_back(scene->render(cTo, *camera, params.camera.image_size, optics, offsets));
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
  framing.max_distance_factor = 1.5;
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
  // General motion follows Tsai & Lenz (1989): the error of BTC falls with the angle of the
  // relative rotations and with the angle between their axes. Pair i tilts the body by
  // [min_tilt, max_tilt] towards a direction that turns by about 360°/n from pair to pair
  // (so that any two pairs tilt about different axes), and yaws alternately left and right
  // by [max_yaw / 2, max_yaw]: every relative motion is a large rotation, and the axes of
  // the relative motions span all three directions.
  // A draw that cannot frame the board, or (with a limit) turns too far from an earlier pair,
  // is drawn again.
  const double phase = uniform(0.0, 2.0 * M_PI);
  for (int i = 0; i < params.pairs; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < params.max_attempts && !placed; ++attempt) {
      double roll = 0.0, pitch = 0.0, yaw = 0.0;
      switch (params.motion) {
        case SyntheticMotion::general: {
          const double step = 2.0 * M_PI / std::max(1, params.pairs);
          const double direction = phase + i * step + uniform(-0.25, 0.25) * step;
          const double magnitude = uniform(vpMath::rad(params.min_tilt_deg), tilt);
          roll = magnitude * std::cos(direction);
          pitch = magnitude * std::sin(direction);
          yaw = (i % 2 == 0 ? 1.0 : -1.0) * uniform(0.5, 1.0) * vpMath::rad(params.max_yaw_deg);
          break;
        }
        case SyntheticMotion::pure_translation: break;
        case SyntheticMotion::yaw_only:
          yaw = uniform(-vpMath::rad(params.max_yaw_deg), vpMath::rad(params.max_yaw_deg));
          break;
      }
      const vpRotationMatrix iRb(vpRxyzVector(roll, pitch, yaw));
      // The camera's attitude follows from the body's; it is placed so that it frames the
      // whole board as a user holding it would (framedTargetPose), then the body follows.
      const vpRotationMatrix iRc = iRb * params.bTc.getRotationMatrix();
      const vpRotationMatrix cRo = iRc.t() * params.iTo.getRotationMatrix();
      const cv::Point2d centre_px = drawCentrePixel(params.camera, params.framing.centre_spread, rng);
      const double factor = uniform(params.framing.min_distance_factor, params.framing.max_distance_factor);
      const auto cTo = framedTargetPose(params.target, params.camera, cRo, centre_px, factor, params.framing);
      if (!cTo) continue;
      SyntheticPosePair pair;
      pair.cTo_true = *cTo;
      pair.iTb_true = params.iTo * cTo->inverse() * cTb;
      bool too_far = false;
      for (const SyntheticPosePair& earlier : pairs) {
        too_far = too_far || rotationAngleDeg(earlier.iTb_true, pair.iTb_true) >= params.max_relative_rotation_deg;
      }
      if (too_far) continue;
      const double rotation_sigma = vpMath::rad(params.rotation_noise_deg);
      pair.iTb = perturbPose(pair.iTb_true, params.translation_noise_m, rotation_sigma, rng);
      pair.cTo = perturbPose(pair.cTo_true, params.translation_noise_m, rotation_sigma, rng);
      pairs.push_back(pair);
      placed = true;
    }
    if (!placed) break;
  }
  return pairs;
}

}  // namespace airground::calib
