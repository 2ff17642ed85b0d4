#pragma once
// Test fixture: renders any planar calibration target (circle grids and charuco boards too,
// which the dataset renderer cannot draw) seen by a distorted pinhole camera, for the
// pattern detector's tests. `airground calib synth` renders through the dataset renderer
// (airground/calib/chessboard_scene.h).
//
// Each output pixel is the mean of supersampling² sub-pixels; each sub-pixel's ray is
// undistorted once per camera, intersected with the target plane and looked up (bilinear)
// in a high-resolution drawing of the target.

#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/calib/calibration_pattern.h"
#include "airground/calib/pinhole_camera.h"

namespace airground::calib {

struct TargetRenderParams {
  int supersampling = 3;          ///< sub-pixels per pixel side (anti-aliasing)
  int texture_px_per_square = 160;  ///< resolution of the drawn target
  double blur_sigma_px = 0.0;     ///< Gaussian optical blur after sampling, pixels
  double pixel_noise_std = 0.0;   ///< Gaussian intensity noise, grey levels
  unsigned char background = 90;  ///< grey level around the target
};

class CalibrationTargetRenderer {
public:
  /// spec must be valid (validatePattern); precomputes the target drawing and the rays.
  CalibrationTargetRenderer(const PatternSpec& spec, const PinholeCamera& camera,
                            const TargetRenderParams& params = {});

  /// The image of the target at pose cTo (rng: the intensity noise).
  cv::Mat render(const vpHomogeneousMatrix& cTo, std::mt19937_64& rng) const;

  const PatternSpec& pattern() const { return spec_; }
  const PinholeCamera& camera() const { return camera_; }

private:
  PatternSpec spec_;
  PinholeCamera camera_;
  TargetRenderParams params_;
  cv::Mat texture_;                 ///< 8-bit drawing of the target
  cv::Matx23d target_to_texture_;   ///< target-plane metres → texture pixels
  cv::Mat rays_;                    ///< CV_64FC2: undistorted normalised ray per sub-pixel
};

/// Draws the target (with a white quiet zone) at px_per_square; fills the affine map from
/// target-plane metres (frame O) to texture pixel coordinates.
cv::Mat drawCalibrationTarget(const PatternSpec& spec, int px_per_square,
                              cv::Matx23d& target_to_texture);

}  // namespace airground::calib
