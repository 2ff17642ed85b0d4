#pragma once
// Finds a calibration pattern in a grey image with OpenCV's detectors and refines the
// points to sub-pixel accuracy (cornerSubPix for chessboard corners; circle-grid centres
// come from blob centroids; charuco corners from cv::aruco's interpolation).
//
// Chessboards: OpenCV's classic quad-based detector (findChessboardCorners) first; where it
// finds nothing, the sector-based one (findChessboardCornersSB, Duda & Frese 2018), which
// copes better with blur, small squares and strong perspective. The two order the corners
// by different rules, so the sector-based result is put into the classic detector's order
// (chessboardCornersInClassicOrder): the points keep meaning the same object points.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/calib/calibration_pattern.h"

namespace airground::calib {

/// Which of OpenCV's chessboard detectors detectPattern runs.
enum class ChessboardDetector {
  classic_then_sector_based,  ///< findChessboardCorners, and findChessboardCornersSB where it fails
  classic,                    ///< findChessboardCorners only
  sector_based,               ///< findChessboardCornersSB only
};

struct PatternDetectorParams {
  ChessboardDetector chessboard_detector = ChessboardDetector::classic_then_sector_based;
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

/// A cols × rows grid of chessboard corners (row-major, as both OpenCV detectors return
/// them, in either detector's order) put into the order of findChessboardCorners: the
/// first corner is the one next to a black outer corner square of the board (the square
/// at O's origin side, OpenCV's board layout), and the rows run so that the first row's
/// direction turned towards the second row is clockwise in the image (x right, y down), as
/// x_O towards y_O is for a camera that sees the board's front. A board whose 180° turn
/// looks the same (cols + rows even) has no such corner to tell; there, as OpenCV does for
/// even × even boards, the first row is the one nearer the image top.
std::vector<cv::Point2f> chessboardCornersInClassicOrder(const cv::Mat& grey, cv::Size grid,
                                                         std::vector<cv::Point2f> corners);

/// Draws the observation over a copy of the image (colour): the points and their order.
cv::Mat annotatePattern(const cv::Mat& grey, const PatternSpec& spec,
                        const PatternObservation& observation);

}  // namespace airground::calib
