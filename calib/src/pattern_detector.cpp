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

/// Smallest distance between grid neighbours, pixels (bounds the sub-pixel window).
double smallestSpacing(const std::vector<cv::Point2f>& points, cv::Size grid) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      const cv::Point2f& p = points[static_cast<size_t>(r * grid.width + c)];
      if (c + 1 < grid.width) smallest = std::min(smallest, cv::norm(p - points[static_cast<size_t>(r * grid.width + c + 1)]));
      if (r + 1 < grid.height) smallest = std::min(smallest, cv::norm(p - points[static_cast<size_t>((r + 1) * grid.width + c)]));
    }
  }
  return smallest;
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

PatternObservation detectChessboard(const cv::Mat& grey, const PatternSpec& spec,
                                    const PatternDetectorParams& params) {
  PatternObservation observation;
  const cv::Size grid = patternGridSize(spec);
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (!cv::findChessboardCorners(grey, grid, observation.image_points, flags)) {
    observation.reason = "no chessboard of " + sizeText(grid) + " inner corners found";
    observation.image_points.clear();
    return observation;
  }
  const double spacing = smallestSpacing(observation.image_points, grid);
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
