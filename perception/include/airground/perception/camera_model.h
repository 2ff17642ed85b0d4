#pragma once
// A calibrated camera: ViSP's intrinsics, the image size they were calibrated for, and, when
// the calibration came from OpenCV, its 5-coefficient distortion (k1 k2 p1 p2 k3), which
// vpCameraParameters cannot hold. Pixel↔normalized conversions go through whichever model
// the camera carries, so callers never branch on it.

#include <array>
#include <optional>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImagePoint.h>

namespace airground::perception {

struct CameraModel {
  /// px, py, u0, v0 and, for a ViSP calibration, its distortion model (kud/kdu or
  /// Kannala-Brandt). Without distortion when opencv_distortion is set.
  vpCameraParameters intrinsics;
  unsigned width = 0;   ///< image width in pixels (0: unknown)
  unsigned height = 0;  ///< image height in pixels (0: unknown)
  /// OpenCV's (k1, k2, p1, p2, k3), when the camera came from OpenCV.
  std::optional<std::array<double, 5>> opencv_distortion;
};

/// A distortion-free pinhole camera.
CameraModel pinholeCamera(double px, double py, double u0, double v0, unsigned width = 0,
                          unsigned height = 0);

/// Normalized image coordinates (x, y) = (X/Z, Y/Z) of a pixel, distortion removed.
std::array<double, 2> pixelToNormalized(const CameraModel& camera, const vpImagePoint& pixel);

/// The pixel where normalized coordinates (x, y) are seen, distortion applied.
vpImagePoint normalizedToPixel(const CameraModel& camera, double x, double y);

}  // namespace airground::perception
