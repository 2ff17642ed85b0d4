#include "airground/calib/pattern_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace airground::calib {

namespace {

std::string sizeText(cv::Size size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

/// cornerSubPix with a window that stays inside the squares around each corner.
/// clear_px is how far from a corner the two squares stay uniform (a charuco marker's edge
/// may be closer than the next corner).
void refineCorners(const cv::Mat& grey, double spacing_px, double clear_px,
                   const PatternDetectorParams& params, std::vector<cv::Point2f>& corners) {
  const double reach = std::min(0.4 * spacing_px, 0.8 * clear_px);
  const int half = std::clamp(static_cast<int>(reach), params.min_subpix_half_window,
                              params.max_subpix_half_window);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                    params.subpix_max_iterations, params.subpix_epsilon_px));
}

void fillFromGrid(const PatternSpec& spec, PatternObservation& observation) {
  const std::vector<cv::Point3f> model = patternPoints(spec);
  observation.object_points = model;
  observation.point_ids.resize(model.size());
  for (size_t k = 0; k < model.size(); ++k) observation.point_ids[k] = static_cast<int>(k);
}

/// Mean grey level inside the grid cell whose corners are grid points k, k + 1, k + cols + 1,
/// k + cols (a 3 × 3 lattice of bilinear samples, clear of the cell's edges).
double cellGrey(const cv::Mat& grey, cv::Size grid, const std::vector<cv::Point2f>& corners, size_t k) {
  const cv::Point2f a = corners[k], b = corners[k + 1], c = corners[k + static_cast<size_t>(grid.width) + 1],
                    d = corners[k + static_cast<size_t>(grid.width)];
  double sum = 0.0;
  int n = 0;
  for (const float s : {0.3f, 0.5f, 0.7f}) {
    for (const float t : {0.3f, 0.5f, 0.7f}) {
      const cv::Point2f p = (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
      cv::Mat pixel;
      cv::getRectSubPix(grey, {1, 1}, p, pixel, CV_32F);
      sum += pixel.at<float>(0, 0);
      ++n;
    }
  }
  return sum / n;
}

PatternObservation detectChessboard(const cv::Mat& grey, const PatternSpec& spec,
                                    const PatternDetectorParams& params) {
  PatternObservation observation;
  const cv::Size grid = patternGridSize(spec);
  const ChessboardDetector which = params.chessboard_detector;
  bool found = false;
  if (which != ChessboardDetector::sector_based) {
    const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
    found = cv::findChessboardCorners(grey, grid, observation.image_points, flags);
  }
  if (!found && which != ChessboardDetector::classic) {
    // Exhaustive: the views the classic detector misses are the hard ones.
    const int flags = cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY;
    found = cv::findChessboardCornersSB(grey, grid, observation.image_points, flags);
    if (found) {
      observation.image_points = chessboardCornersInClassicOrder(grey, grid, std::move(observation.image_points));
    }
  }
  if (!found) {
    observation.reason = "no chessboard of " + sizeText(grid) + " inner corners found";
    observation.image_points.clear();
    return observation;
  }
  const double spacing = smallestGridSpacing(observation.image_points, grid);
  refineCorners(grey, spacing, spacing, params, observation.image_points);
  observation.found = true;
  fillFromGrid(spec, observation);
  return observation;
}

PatternObservation detectCircles(const cv::Mat& grey, const PatternSpec& spec) {
  PatternObservation observation;
  const cv::Size grid = patternGridSize(spec);
  if (!cv::findCirclesGrid(grey, grid, observation.image_points, cv::CALIB_CB_SYMMETRIC_GRID)) {
    observation.reason = "no symmetric grid of " + sizeText(grid) + " circles found";
    observation.image_points.clear();
    return observation;
  }
  observation.found = true;
  fillFromGrid(spec, observation);
  return observation;
}

PatternObservation detectCharuco(const cv::Mat& grey, const PatternSpec& spec,
                                 const PatternDetectorParams& params) {
  PatternObservation observation;
  const cv::Ptr<cv::aruco::CharucoBoard> board = makeCharucoBoard(spec);
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(grey, board->dictionary, marker_corners, marker_ids);
  if (marker_ids.empty()) {
    observation.reason = "no " + spec.dictionary + " marker of the charuco board found";
    return observation;
  }
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, board, corners, ids);
  if (static_cast<int>(ids.size()) < params.min_charuco_corners) {
    observation.reason = "only " + std::to_string(ids.size()) + " charuco corners found (" +
                         std::to_string(params.min_charuco_corners) + " needed)";
    return observation;
  }
  if (cv::aruco::testCharucoCornersCollinear(board, ids)) {
    observation.reason = "the charuco corners found are collinear";
    return observation;
  }
  // cv::aruco refines with a fixed window; refine again with one sized to the squares seen.
  double spacing = std::numeric_limits<double>::infinity();
  for (const auto& marker : marker_corners) {
    for (int i = 0; i < 4; ++i) spacing = std::min(spacing, cv::norm(marker[i] - marker[(i + 1) % 4]));
  }
  spacing *= spec.square_m / spec.marker_m;
  const double clear = spacing * (spec.square_m - spec.marker_m) / (2.0 * spec.square_m);
  refineCorners(grey, spacing, clear, params, corners);
  const std::vector<cv::Point3f> model = patternPoints(spec);
  observation.found = true;
  observation.image_points = corners;
  observation.point_ids = ids;
  for (int id : ids) observation.object_points.push_back(model[static_cast<size_t>(id)]);
  return observation;
}

}  // namespace

std::vector<cv::Point2f> chessboardCornersInClassicOrder(const cv::Mat& grey, cv::Size grid,
                                                         std::vector<cv::Point2f> corners) {
  const int w = grid.width, h = grid.height;
  auto at = [&](const std::vector<cv::Point2f>& p, int col, int row) { return p[static_cast<size_t>(row * w + col)]; };
  // The orientation of the grid in the image: first row's direction × first column's.
  auto clockwise = [&](const std::vector<cv::Point2f>& p) {
    const cv::Point2f along = at(p, w - 1, 0) - at(p, 0, 0), down = at(p, 0, h - 1) - at(p, 0, 0);
    return along.x * down.y - along.y * down.x > 0.0f;
  };
  if (!clockwise(corners)) {  // mirrored: reverse the order within each row
    for (int r = 0; r < h; ++r) {
      std::reverse(corners.begin() + r * w, corners.begin() + (r + 1) * w);
    }
  }
  // The two clockwise orders are this one and its 180° turn (the whole list reversed).
  std::vector<cv::Point2f> turned(corners.rbegin(), corners.rend());
  bool keep;
  if ((w + h) % 2 == 1) {
    // The first inner square is black in OpenCV's layout; the turned order's first square
    // is the last one, white when cols + rows is odd.
    keep = cellGrey(grey, grid, corners, 0) <= cellGrey(grey, grid, turned, 0);
  } else {
    keep = at(corners, 0, h - 1).y >= at(corners, 0, 0).y;
  }
  return keep ? corners : turned;
}

PatternObservation detectPattern(const cv::Mat& grey, const PatternSpec& spec,
                                 const PatternDetectorParams& params) {
  switch (spec.kind) {
    case PatternKind::chessboard: return detectChessboard(grey, spec, params);
    case PatternKind::circles: return detectCircles(grey, spec);
    case PatternKind::charuco: return detectCharuco(grey, spec, params);
  }
  return {};
}

cv::Mat annotatePattern(const cv::Mat& grey, const PatternSpec& spec,
                        const PatternObservation& observation) {
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  if (!observation.found) {
    cv::putText(colour, observation.reason, {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 255}, 2);
    return colour;
  }
  if (spec.kind == PatternKind::charuco) {
    cv::aruco::drawDetectedCornersCharuco(colour, observation.image_points, observation.point_ids);
  } else {
    cv::drawChessboardCorners(colour, patternGridSize(spec), observation.image_points, true);
  }
  return colour;
}

}  // namespace airground::calib
