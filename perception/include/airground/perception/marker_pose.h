#pragma once
// Pose CTM of a square marker from its four corners. The corners are undistorted with the
// camera model, IPPE (Collins & Bartoli 2014, cv::solvePnPGeneric SOLVEPNP_IPPE_SQUARE) gives
// the two poses a square admits, each is refined by ViSP's virtual visual servoing (vpPose),
// and the one with the lower reprojection error wins. The marker frame M is DESIGN.md's:
// origin at the centre, x right, y up, z out of the marker; corners TL, TR, BR, BL.

#include <array>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImagePoint.h>

#include "airground/core/result.h"
#include "airground/perception/camera_model.h"
#include "airground/perception/marker_detection.h"

namespace airground::perception {

struct MarkerPoseParams {
  /// A pose is ambiguous when the other solution's RMS reprojection error is below this
  /// multiple of the chosen one's: the image cannot tell the square from its mirror tilt.
  /// Simulated 18–26 px markers with 0.3 px corner noise: 90% of the picks whose rotation is
  /// off by more than 0.1 rad had a ratio below 3.
  double ambiguity_ratio = 3.0;
  /// … or within this many pixels of it: when the corners are nearly exact (a clean,
  /// sharp marker), both errors are a few hundredths of a pixel and their ratio is
  /// noise, yet a difference this far below what the detector's corners are good for
  /// (~0.1 px RMS) cannot tell the two poses apart either.
  double ambiguity_margin_px = 0.2;
  /// Virtual visual servoing (vpPose::VIRTUAL_VS): at most this many iterations…
  int vvs_max_iterations = 200;
  /// …stopping when the residual changes by less than this (normalized coordinates²).
  double vvs_epsilon = 1e-10;
};

struct MarkerPose {
  vpHomogeneousMatrix cMo;              ///< the chosen pose, CTM
  double reprojection_error_px = 0.0;   ///< RMS over the four corners
  vpHomogeneousMatrix alternative_cMo;  ///< the other planar solution
  double alternative_error_px = 0.0;    ///< its RMS reprojection error
  bool ambiguous = false;  ///< the two errors are within ambiguity_ratio or ambiguity_margin_px
};

/// The corners of a marker of side `side_m` in its own frame M, in the order TL, TR, BR, BL.
std::array<std::array<double, 3>, 4> markerCornersInMarkerFrame(double side_m);

/// RMS distance in pixels between `corners` and the marker's corners projected under cMo.
double reprojectionErrorPx(const std::array<vpImagePoint, 4>& corners, double side_m,
                           const CameraModel& camera, const vpHomogeneousMatrix& cMo);

/// The pose of a marker of side `side_m` whose corners (TL, TR, BR, BL, pixels) are given.
/// Fails, with a one-line reason, on degenerate corners or a non-positive side.
Result<MarkerPose> estimateMarkerPose(const std::array<vpImagePoint, 4>& corners, double side_m,
                                      const CameraModel& camera,
                                      const MarkerPoseParams& params = {});

/// Fills cMo, reprojection_error_px and ambiguous of every detection whose pose can be
/// estimated; the others keep an empty cMo.
void addMarkerPoses(std::vector<MarkerDetection>& detections, double side_m,
                    const CameraModel& camera, const MarkerPoseParams& params = {});

}  // namespace airground::perception
