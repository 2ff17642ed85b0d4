#pragma once
// Camera-to-body (hand-eye, eye-in-hand) calibration: from pairs of a body pose ITB (motion
// capture) and the pose CTO of a target fixed in I, the constant BTC such that
// ITO = ITB · BTC · CTO is the same for every pair. Solved with ViSP's
// vpHandEyeCalibration and cross-checked against OpenCV's calibrateHandEye methods.

#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"

namespace airground::calib {

struct HandEyePair {
  std::string name;  ///< for reports ("pair 3", the image file, ...)
  vpHomogeneousMatrix iTb;
  vpHomogeneousMatrix cTo;
};

struct HandEyeParams {
  /// Fewer pairs is an error: two relative motions with distinct rotation axes need three.
  int min_pairs = 3;
  /// Below this largest relative rotation the motions are pure translation (BTC's rotation
  /// is not determined), degrees.
  double min_rotation_deg = 5.0;
  /// Below this spread of the relative rotation axes (sqrt of the ratio of the second to
  /// the first eigenvalue of Σ θ²·a·aᵀ) the rotations share one axis, and BTC's translation
  /// along it is not determined.
  double min_axis_spread = 0.1;
  /// A cross-check further than this from ViSP's BTC is flagged as disagreeing. OpenCV 4.6's
  /// Tsai and Daniilidis break on a relative motion of 120° or more (see
  /// kOpenCvQuaternionSignLimitDeg), so a disagreement of theirs on such a set alone does not
  /// condemn ViSP's estimate; Park's and Horaud's methods agree with ViSP's there.
  double cross_check_tolerance_m = 0.005;
  double cross_check_tolerance_deg = 0.5;
};

/// OpenCV 4.6's calibrateHandEye turns each relative motion (of the body and of the camera)
/// into a quaternion with rot2quat, whose sign is positive w only while the trace of the
/// rotation is positive, that is below 120°; from 120° on it fixes the sign by the largest
/// diagonal element instead, separately for the body's and the camera's motion, and the two
/// come out with opposite signs as soon as BTC permutes the axes (a downward camera does).
/// Tsai's and Daniilidis' equations for such a motion then contradict the others: one such
/// motion out of 45 moves Tsai's BTC by ~0.7 m (opencv/opencv#24871, fixed upstream after 4.6 by opencv/opencv#24897).
constexpr double kOpenCvQuaternionSignLimitDeg = 120.0;

/// Most pose pairs calibrated at once. ViSP 3.5's vpHandEyeCalibration appends one block per
/// motion between every two pairs to its matrices with vpMatrix::stack, which copies the
/// whole matrix each time, so its time grows as the fourth power of the pair count (perf:
/// 78% of the time in vpMatrix::stack's memmove and page faults). Measured (CPU): 50 pairs
/// 0.4 s, 80 pairs 1.5 s, 100 pairs 10 s plus 6 s of page faults, 200 pairs over 120 s.
constexpr int kMaxHandEyePairs = 80;

/// How far one pair is from the consensus: ITB·BTC·CTO against the mean ITO.
struct PairResidual {
  std::string name;
  double translation_m = 0.0;
  double rotation_deg = 0.0;
};

/// Another solver's BTC and how far it is from ViSP's.
struct HandEyeCrossCheck {
  std::string method;  ///< "opencv-tsai", "opencv-park", "opencv-horaud", "opencv-daniilidis"
  vpHomogeneousMatrix bTc;
  double translation_diff_m = 0.0;
  double rotation_diff_deg = 0.0;
  bool agrees = true;  ///< within HandEyeParams' cross-check tolerances
  /// Why it disagrees, when that is known (OpenCV 4.6's quaternion signs); else empty.
  std::string note;
};

struct HandEyeCalibration {
  vpHomogeneousMatrix bTc;  ///< ViSP's estimate
  vpHomogeneousMatrix iTo;  ///< the target's mean pose in I under bTc
  std::vector<PairResidual> residuals;
  double rms_translation_m = 0.0;
  double rms_rotation_deg = 0.0;
  std::vector<HandEyeCrossCheck> cross_checks;
  /// Relative body motions (one per two pairs), those of kOpenCvQuaternionSignLimitDeg or
  /// more, and the largest relative rotation, degrees.
  int motions = 0;
  int wide_motions = 0;
  double largest_motion_deg = 0.0;
  /// Empty when the motions determine BTC; otherwise one sentence per problem.
  std::vector<std::string> degeneracies;
};

/// Problems of the motion set that leave BTC undetermined (see HandEyeParams).
std::vector<std::string> motionDegeneracies(const std::vector<HandEyePair>& pairs,
                                            const HandEyeParams& params = {});

/// Errors: fewer pairs than params.min_pairs, or ViSP's solver failing. A degenerate set is
/// solved anyway and reported in `degeneracies`.
Result<HandEyeCalibration> calibrateHandEye(const std::vector<HandEyePair>& pairs,
                                            const HandEyeParams& params = {});

/// Translation distance (m) and rotation angle (deg) between two poses.
double translationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b);
double rotationAngleDeg(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b);

}  // namespace airground::calib
