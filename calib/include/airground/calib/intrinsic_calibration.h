#pragma once
// Intrinsic calibration from views of a planar target, with ViSP's vpCalibration (one radial
// coefficient, ViSP's kud/kdu model) or OpenCV's calibrateCamera (k1, k2, p1, p2, k3), and
// the diagnostics a user needs to trust it: per-view and global RMS reprojection error,
// parameter standard deviations, outlier views, and image regions that saw no points.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/calib/pattern_detector.h"
#include "airground/calib/pinhole_camera.h"
#include "airground/core/result.h"

namespace airground::calib {

enum class CameraModelKind { visp, opencv };

/// "visp" | "opencv".
Result<CameraModelKind> parseCameraModelKind(const std::string& name);
std::string cameraModelKindName(CameraModelKind kind);

/// One view whose pattern was found.
struct CalibrationView {
  std::string name;  ///< the image file, as reported
  PatternObservation observation;
};

struct IntrinsicCalibrationParams {
  /// Fewer found views than this is an error: a planar target needs three views to fix
  /// the focal lengths, the principal point and the distortion together (Zhang 2000).
  int min_views = 3;
  /// A view is an outlier when its RMS error exceeds this multiple of the median view RMS.
  double outlier_ratio = 2.0;
  /// The image is split into coverage_cols × coverage_rows regions for the coverage check.
  int coverage_cols = 3;
  int coverage_rows = 3;
  /// cv::calibrateCamera flags (0: all five distortion coefficients, free aspect ratio).
  int opencv_flags = 0;
  /// Gain of ViSP's virtual-visual-servoing iterations (vpCalibration::setLambda): ViSP's
  /// default 0.25 needs thousands of iterations on 20 views; 1 is Gauss–Newton, which
  /// converges from the homography initialisation in the fewest (each is an SVD of the
  /// whole problem's Jacobian).
  double visp_gain = 1.0;
  /// Levenberg–Marquardt stop for OpenCV: iterations and relative change.
  int opencv_max_iterations = 100;
  double opencv_epsilon = 1e-12;
};

struct ViewFit {
  std::string name;
  double rms_px = 0.0;       ///< RMS reprojection error of the view, pixels
  bool outlier = false;
  vpHomogeneousMatrix cTo;   ///< estimated pose of the target
};

struct ParameterDeviation {
  std::string name;  ///< "fx", "k1", ...
  double value = 0.0;
  double std_dev = 0.0;
};

struct IntrinsicCalibration {
  CameraModelKind model = CameraModelKind::opencv;
  /// The estimate as OpenCV's model (for the visp model: k1 = kud, the rest zero).
  PinholeCamera camera;
  /// The estimate as ViSP's model (visp model only; kdu is ViSP's inverse coefficient).
  vpCameraParameters visp;
  /// RMS reprojection error over all points, pixels: sqrt(mean |observed - projected|²),
  /// with the undistorted-to-distorted projection of either model.
  double rms_px = 0.0;
  std::vector<ParameterDeviation> parameters;
  std::vector<ViewFit> views;
};

/// Calibrates with the chosen model. Errors: fewer views than params.min_views, or the
/// optimiser failing; each names what went wrong.
Result<IntrinsicCalibration> calibrateIntrinsics(CameraModelKind model,
                                                 const std::vector<CalibrationView>& views,
                                                 cv::Size image_size,
                                                 const IntrinsicCalibrationParams& params = {});

/// The views of `views` that `calibration` did not mark as outliers.
std::vector<CalibrationView> withoutOutliers(const std::vector<CalibrationView>& views,
                                             const IntrinsicCalibration& calibration);

/// Names of the image regions ("top-left", "centre", ... for 3 × 3, otherwise
/// "row R col C") in which no view had a point.
std::vector<std::string> uncoveredRegions(const std::vector<CalibrationView>& views,
                                          cv::Size image_size,
                                          const IntrinsicCalibrationParams& params = {});

}  // namespace airground::calib
