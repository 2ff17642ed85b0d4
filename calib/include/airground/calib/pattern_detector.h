#pragma once
// Finds a calibration pattern in a grey image with OpenCV's detectors and refines the
// points to sub-pixel accuracy (cornerSubPix for chessboard corners; circle-grid centres
// come from blob centroids; charuco corners from cv::aruco's interpolation).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/calib/calibration_pattern.h"

namespace airground::calib {

struct PatternDetectorParams {
  /// Largest cornerSubPix half-window, pixels; shrunk to 0.4 of the smallest corner spacing
  /// so that the window never reaches the next corner.
  int max_subpix_half_window = 6;
  /// Smallest cornerSubPix half-window, pixels.
  int min_subpix_half_window = 2;
  /// cornerSubPix stops after this many iterations or a move below subpix_epsilon_px.
  int subpix_max_iterations = 100;
  double subpix_epsilon_px = 1e-4;
  /// Charuco views with fewer interpolated corners are rejected (a homography and a pose
  /// need well more than 4 points).
  int min_charuco_corners = 8;
};

/// One image's pattern: found or not (with the reason), and its points.
struct PatternObservation {
  bool found = false;
  std::string reason;                      ///< why not found; empty when found
  std::vector<cv::Point2f> image_points;   ///< pixels, centre of pixel (0,0) at (0,0)
  std::vector<cv::Point3f> object_points;  ///< the same points in the target frame O
  std::vector<int> point_ids;              ///< index of each point in patternPoints()
};

/// Detects the pattern of a validated spec in an 8-bit grey image.
PatternObservation detectPattern(const cv::Mat& grey, const PatternSpec& spec,
                                 const PatternDetectorParams& params = {});

/// Draws the observation over a copy of the image (colour): the points and their order.
cv::Mat annotatePattern(const cv::Mat& grey, const PatternSpec& spec,
                        const PatternObservation& observation);

}  // namespace airground::calib
