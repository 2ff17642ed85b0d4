#pragma once
// Calibration data with known truth: image sets of a planar target seen by a distorted
// camera, rendered through the dataset renderer (chessboard_scene.h), and body/target pose
// pairs for hand-eye calibration, both with controlled noise.

#include <optional>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/calib/calibration_pattern.h"
#include "airground/calib/chessboard_scene.h"
#include "airground/calib/pinhole_camera.h"
#include "airground/render/scene_renderer.h"

namespace airground::calib {

/// How a target is framed in a view: where its centre is, how close it is, what of it must
/// be seen.
struct TargetFraming {
  /// Where the ray to the board's centre meets the image: within ± centre_spread / 2 of the
  /// image size around the image centre.
  double centre_spread = 0.2;
  /// Distance: uniform between these multiples of the nearest distance at which the whole
  /// board is in the image (1: as close as it can be).
  double min_distance_factor = 1.0;
  double max_distance_factor = 1.0;
  /// The board's outer extent grown by this many squares (the paper around the squares, as
  /// a user keeps it in view) stays inside the image.
  double margin_squares = 1.0;
  /// Every square of the board is at least this many pixels on each side in the image. A
  /// board tilted by 45° as close as it fits shows its far squares at 7–10 px, where
  /// OpenCV's classic detector loses them: to split the diagonally touching black squares
  /// it dilates the binarised image, which erases squares that small. A careful user keeps
  /// the far squares resolvable (moves the board away or tilts it less); so do we.
  double min_square_px = 10.0;
};

/// The pose cTo with rotation cRo that puts the target's centre on the ray through pixel
/// centre_px, at `distance_factor` times the nearest distance at which the target and its
/// margin are wholly in the image; none if it does not fit there or a square is smaller
/// than framing.min_square_px.
std::optional<vpHomogeneousMatrix> framedTargetPose(const PatternSpec& spec, const PinholeCamera& camera,
                                                    const vpRotationMatrix& cRo, const cv::Point2d& centre_px,
                                                    double distance_factor, const TargetFraming& framing);

struct TargetPoseSamplingParams : TargetFraming {
  // A careful user's view set: the board tilted in every direction by up to ~45°, as close
  // as it can be while wholly in view, so that it fills the image and its corners reach the
  // image's corners, where the distortion is largest (Zhang 2000; OpenCV's calibration
  // tutorial). Small boards in the image leave the distortion and the principal point
  // entangled (OpenCV's p1, p2 trade off against cx, cy).
  double max_tilt_deg = 45.0;    ///< tilt of the board from fronto-parallel, uniform in [0, max]
  double max_roll_deg = 30.0;    ///< rotation about the optical axis (±)
  int max_attempts = 2000;       ///< draws per view before giving up (rejected draws are redrawn)
};

/// n poses cTo from which the whole target, its margin and its smallest square are seen as
/// params ask; random, deterministic for a seed (a rejected draw is drawn again from rng).
/// Returns fewer than n only if a view could not be placed within max_attempts.
std::vector<vpHomogeneousMatrix> sampleTargetPoses(const PatternSpec& spec, const PinholeCamera& camera, int n,
                                                   std::mt19937_64& rng,
                                                   const TargetPoseSamplingParams& params = {});

/// The reference synthetic camera: 640 × 480, fx 600, fy 596, (322.5, 238.5), k1 = -0.12.
/// One radial coefficient, so that ViSP's and OpenCV's models can both represent it.
PinholeCamera referenceSyntheticCamera();

struct SyntheticIntrinsicsParams {
  PinholeCamera camera = referenceSyntheticCamera();
  /// 22 × 17 inner corners of 11 mm (an A4 sheet; one side even, one odd, so that the
  /// board's orientation is unambiguous): with 88 corners (11 × 8) and OpenCV's five
  /// coefficients, 20 views fix the principal point only to ~1.2 px (1σ) at 0.3 px of corner
  /// noise; 374 corners bring it to ~0.4 px.
  PatternSpec pattern = {PatternKind::chessboard, 22, 17, 0.011, 0.0, "DICT_4X4_50"};
  int views = 20;
  double corner_noise_px = 0.3;     ///< σ per image axis of the offset of every point
  render::Optics optics;          ///< blur and intensity noise (seeded per view from rng)
  ChessboardSceneParams scene;
  TargetPoseSamplingParams poses;
};

struct SyntheticIntrinsics {
  PinholeCamera camera;
  PatternSpec pattern;
  std::vector<vpHomogeneousMatrix> cTo;             ///< one per view
  std::vector<cv::Mat> images;                      ///< 8-bit grey
  std::vector<std::vector<cv::Point2d>> points_px;  ///< where each point was drawn (noise included)
};

/// Renders params.views views through the dataset renderer; errors if the poses cannot be
/// placed in the image, or if the pattern or the camera is one the renderer cannot draw.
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
  /// The target (a chessboard on the floor at iTo) and the camera that sees it: every pair
  /// sees the whole board with a square of margin and its squares at 10 px or more, so that
  /// `calib synth extrinsics --images` makes images whose target is found.
  /// 9 × 6 inner corners of 30 mm (an A3 sheet): the 11 mm squares of the intrinsics board
  /// cannot be framed at 10 px per square when the body is tilted by 30–45° and yawed.
  PatternSpec target = {PatternKind::chessboard, 9, 6, 0.03, 0.0, "DICT_4X4_50"};
  PinholeCamera camera = referenceSyntheticCamera();
  /// Close, as Tsai & Lenz advise (the rotation noise of ITB and CTO moves the target by the
  /// angle times the camera-to-target distance): 1–1.5 times the nearest distance at which
  /// the board fits.
  TargetFraming framing;  ///< default: max_distance_factor 1.5 (set by the constructor)
  double min_tilt_deg = 30.0;        ///< tilt of the body from level (general motion), smallest
  double max_tilt_deg = 45.0;        ///< and largest (the body tilted by hand)
  double max_yaw_deg = 60.0;          ///< yaw range (±)
  /// A pair whose rotation from an earlier pair is this large or larger is drawn again.
  /// OpenCV 4.6's Tsai and Daniilidis cross-checks fail on relative motions of 120° or more
  /// (kOpenCvQuaternionSignLimitDeg); below ~110° they hold, but the larger rotations Tsai &
  /// Lenz ask for go, and ViSP's BTC suffers (1 mm / 0.1° noise, seeds 1–40: worst 8.4 mm at
  /// 110° against 3.0 mm without a limit). So no limit by default: the cross-checks say why
  /// they disagree.
  double max_relative_rotation_deg = 180.0;
  int max_attempts = 2000;           ///< draws per pair before giving up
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

/// params.pairs pairs; random, deterministic for a seed (a rejected draw is drawn again from
/// rng). Returns fewer only if a pair could not be placed within params.max_attempts.
std::vector<SyntheticPosePair> makeSyntheticPosePairs(const SyntheticPosePairsParams& params,
                                                      std::mt19937_64& rng);

/// pose · exp(noise): Gaussian translation (σ per axis, metres) and rotation vector
/// (σ per axis, radians), applied in the pose's own frame.
vpHomogeneousMatrix perturbPose(const vpHomogeneousMatrix& pose, double translation_sigma,
                                double rotation_sigma, std::mt19937_64& rng);

}  // namespace airground::calib
