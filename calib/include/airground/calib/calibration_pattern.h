#pragma once
// The planar calibration targets the calibration tools understand, and their geometry.
//
// Target frame O (OpenCV's convention): origin at the first point of the pattern, x along
// the columns, y along the rows, z = x × y pointing into the board (away from a camera that
// sees its front). Units are metres.
//   chessboard: cols × rows inner corners (OpenCV's patternSize); origin at the top-left
//               inner corner; square side `square_m`.
//   circles:    symmetric grid of cols × rows circles; centre spacing `square_m`; origin at
//               the top-left centre. Circle diameter is half the spacing when rendered.
//   charuco:    cols × rows squares (cv::aruco::CharucoBoard squaresX, squaresY), markers of
//               side `marker_m` from dictionary `dictionary`; (cols-1) × (rows-1) inner
//               corners; origin at the board's top-left outer corner (as cv::aruco).

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/core.hpp>

#include "airground/core/result.h"

namespace airground::calib {

enum class PatternKind { chessboard, circles, charuco };

struct PatternSpec {
  PatternKind kind = PatternKind::chessboard;
  int cols = 9;                       ///< see the header comment for each kind
  int rows = 6;
  double square_m = 0.03;             ///< square side or circle spacing, metres
  double marker_m = 0.0;              ///< charuco marker side, metres
  std::string dictionary = "DICT_4X4_50";  ///< charuco dictionary (OpenCV name)
};

/// "chessboard" | "circles" | "charuco" (the command-line spelling).
Result<PatternKind> parsePatternKind(const std::string& name);
std::string patternKindName(PatternKind kind);

/// Checks sizes and, for charuco, the marker side and dictionary; errors name the field.
Status validatePattern(const PatternSpec& spec);

/// A predefined ArUco dictionary by its OpenCV name ("DICT_4X4_50", ...).
Result<cv::Ptr<cv::aruco::Dictionary>> arucoDictionary(const std::string& name);

/// The charuco board of a validated charuco spec.
cv::Ptr<cv::aruco::CharucoBoard> makeCharucoBoard(const PatternSpec& spec);

/// Number of points of the pattern as a grid (columns, rows): chessboard corners, circle
/// centres, or charuco inner corners. Point k is at grid (k % cols, k / cols).
cv::Size patternGridSize(const PatternSpec& spec);

/// All points of the pattern in O, in OpenCV's order (index k as in patternGridSize).
std::vector<cv::Point3f> patternPoints(const PatternSpec& spec);

/// The board's outer extent in O (x0, y0, width, height), the area a camera must see.
cv::Rect2d patternExtent(const PatternSpec& spec);

/// Smallest distance between row or column neighbours of image points laid out as a grid
/// (grid.width × grid.height, row-major), pixels.
template <class Point>
double smallestGridSpacing(const std::vector<Point>& points, cv::Size grid) {
  double smallest = std::numeric_limits<double>::infinity();
  auto at = [&](int r, int c) { return points[static_cast<size_t>(r * grid.width + c)]; };
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      if (c + 1 < grid.width) smallest = std::min(smallest, static_cast<double>(cv::norm(at(r, c) - at(r, c + 1))));
      if (r + 1 < grid.height) smallest = std::min(smallest, static_cast<double>(cv::norm(at(r, c) - at(r + 1, c))));
    }
  }
  return smallest;
}

}  // namespace airground::calib
