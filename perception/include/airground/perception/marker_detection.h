#pragma once
// One detected fiducial marker in one image.

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImagePoint.h>

namespace airground::perception {

struct MarkerDetection {
  int id = -1;
  /// Corners in OpenCV's order (top-left, top-right, bottom-right, bottom-left of the
  /// marker in its own frame M), in pixels; the centre of pixel (0,0) is at (0,0).
  /// vpImagePoint stores (i, j) = (v, u).
  std::array<vpImagePoint, 4> corners;
  /// Bits corrected while decoding (0 for a perfect read).
  int bit_errors = 0;
  /// Per corner (same order), in [0, 1], from the robust detector's sub-pixel refinement:
  /// the fraction of the two edges next to the corner that were clean and fitted (see
  /// RefinedCorners). 1: both edges clean up to the corner; low: a stroke, shadow or the
  /// image border hid them, the corner is extrapolated. Empty from the baseline detectors,
  /// and where the refinement failed and the candidate's own corners were kept (then 0).
  std::optional<std::array<float, 4>> corner_confidence;
  /// corner_confidence as the JSON outputs write it: to 4 decimals (a float's 0.8 would
  /// print as 0.800000011920929).
  std::array<double, 4> cornerConfidenceRounded() const {
    std::array<double, 4> out{};
    if (corner_confidence)
      for (std::size_t i = 0; i < 4; ++i) out[i] = std::round(static_cast<double>((*corner_confidence)[i]) * 1e4) / 1e4;
    return out;
  }
  /// Pose of the marker in the camera frame (CTM), when a camera and marker size are set.
  std::optional<vpHomogeneousMatrix> cMo;
  /// RMS reprojection error of the four corners under cMo, in pixels.
  double reprojection_error_px = 0.0;
  /// True when the two planar-pose solutions of a square seen nearly head-on have close
  /// reprojection errors, so the chosen one may be the mirror of the truth.
  bool ambiguous = false;
};

}  // namespace airground::perception
