#pragma once
// Renders a planar calibration target seen by a distorted pinhole camera, with known truth:
// the ground truth the calibration tools are validated against (`airground calib synth`).
//
// Each output pixel is the mean of supersampling² sub-pixels; each sub-pixel's ray is
// undistorted once per camera, intersected with the target plane and looked up (bilinear)
// in a high-resolution drawing of the target. Per-point offsets move every pattern point by
// an exact number of pixels (a smooth, bilinearly interpolated warp of the target between
// its points), which is how corner noise of known size is put into the images.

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

  /// The image of the target at pose cTo. point_offsets_px, when not empty, holds one pixel
  /// offset per pattern point (patternPoints order) added to its true image position.
  cv::Mat render(const vpHomogeneousMatrix& cTo, const std::vector<cv::Point2d>& point_offsets_px,
                 std::mt19937_64& rng) const;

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

struct TargetPoseSamplingParams {
  // Defaults follow good calibration practice: strongly tilted targets filling most of the
  // image fix the principal point far better than fronto-parallel ones.
  double min_fill = 0.6;        ///< target width over image width seen head-on, smallest
  double max_fill = 0.95;       ///< and largest
  double min_tilt_deg = 30.0;   ///< tilt of the target plane from fronto-parallel
  double max_tilt_deg = 65.0;
  double max_roll_deg = 30.0;   ///< rotation about the optical axis
  double margin_px = 12.0;      ///< the whole target stays this far inside the image
  int max_attempts = 2000;      ///< draws per view before giving up
};

/// n poses cTo from which the whole target is seen inside the image; random, seeded.
/// Returns fewer than n only if a view could not be placed within max_attempts.
std::vector<vpHomogeneousMatrix> sampleTargetPoses(const PatternSpec& spec,
                                                   const PinholeCamera& camera, int n,
                                                   std::mt19937_64& rng,
                                                   const TargetPoseSamplingParams& params = {});

}  // namespace airground::calib
