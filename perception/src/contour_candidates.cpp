#include "airground/perception/contour_candidates.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "airground/perception/quad_fit.h"
#include "airground/perception/threshold_components.h"

namespace airground::perception {

std::vector<int> contourThresholdWindows(const ContourCandidateParams& params) {
  std::vector<int> windows;
  const int step = std::max(1, params.window_step_px);
  for (int w = std::max(3, params.window_min_px); w <= std::max(3, params.window_max_px); w += step) {
    windows.push_back(w | 1);  // adaptiveThreshold needs an odd window
  }
  return windows;
}

namespace {

// Mean distance between corresponding corners, at the best of the four cyclic shifts.
double meanCornerDistance(const std::array<cv::Point2f, 4>& a, const std::array<cv::Point2f, 4>& b) {
  double best = 1e30;
  for (int shift = 0; shift < 4; ++shift) {
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) sum += cv::norm(a[i] - b[(i + shift) % 4]);
    best = std::min(best, sum / 4.0);
  }
  return best;
}

}  // namespace

std::vector<MarkerCandidate> quadOutlines(const cv::Mat& dark, cv::Size image_size,
                                          const ContourCandidateParams& params) {
  const double larger_side = std::max(image_size.width, image_size.height);
  const double min_perimeter = params.min_perimeter_rate * larger_side;
  const double max_perimeter = params.max_perimeter_rate * larger_side;
  std::vector<std::vector<cv::Point>> contours;
  // Every level: a marker's outline can sit inside another dark region's hole.
  cv::findContours(dark, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  std::vector<MarkerCandidate> quads;
  std::vector<cv::Point> polygon;
  for (const std::vector<cv::Point>& contour : contours) {
    // As OpenCV, the number of contour pixels stands for the perimeter.
    const double length = static_cast<double>(contour.size());
    if (length < min_perimeter || length > max_perimeter) continue;
    cv::approxPolyDP(contour, polygon, length * params.polygon_accuracy_rate, true);
    if (polygon.size() != 4 || !cv::isContourConvex(polygon)) continue;
    const double min_side = length * params.min_corner_distance_rate;
    bool ok = true;
    for (int i = 0; i < 4 && ok; ++i) ok = cv::norm(polygon[(i + 1) % 4] - polygon[i]) >= min_side;
    if (!ok) continue;
    MarkerCandidate candidate;
    for (int i = 0; i < 4; ++i) candidate.corners[i] = cv::Point2f(polygon[i]);
    candidate.near_image_border = !insideImageBorder(candidate.corners, image_size, params.min_border_distance_px);
    // Clockwise in the image (y down), as the decoder expects.
    const cv::Point2f d1 = candidate.corners[1] - candidate.corners[0];
    const cv::Point2f d2 = candidate.corners[2] - candidate.corners[0];
    if (d1.x * d2.y - d1.y * d2.x < 0) std::swap(candidate.corners[1], candidate.corners[3]);
    candidate.side_px = quadMeanSide(candidate.corners);
    quads.push_back(candidate);
  }
  return quads;
}

std::vector<MarkerCandidate> findContourCandidates(const cv::Mat& grey,
                                                   const ContourCandidateParams& params) {
  std::vector<MarkerCandidate> all;
  cv::Mat dark;
  for (const int window : contourThresholdWindows(params)) {
    dark = thresholdDarkAdaptive(grey, window, params.threshold_offset);
    std::vector<MarkerCandidate> quads = quadOutlines(dark, grey.size(), params);
    all.insert(all.end(), quads.begin(), quads.end());
  }
  // Largest first, so that of one outline seen by several thresholds the outermost stays,
  // and a marker is read before the squares inside it.
  std::stable_sort(all.begin(), all.end(),
                   [](const MarkerCandidate& l, const MarkerCandidate& r) { return l.side_px > r.side_px; });
  // Two outlines closer than the limit have centres closer than it too (the centres'
  // distance is the norm of the corners' mean difference, at most their mean distance):
  // only the kept outlines whose centre lies within the limit in x are compared, found in
  // a list sorted by x. Comparing every pair cost the square of their number: 0.8 s for
  // the 3 560 quads of a 128×97 image of a three-pixel period (found by the detector fuzz
  // target), where cv::aruco::detectMarkers, which compares every pair, takes 2.9 s.
  std::vector<MarkerCandidate> kept;
  std::vector<std::pair<float, std::size_t>> by_x;  // (centre x, index in kept), sorted
  for (const MarkerCandidate& c : all) {
    const double limit = params.same_outline_rate * 4.0 * c.side_px;
    const cv::Point2f centre = 0.25f * (c.corners[0] + c.corners[1] + c.corners[2] + c.corners[3]);
    const float reach = static_cast<float>(limit) + 1e-3f;  // a margin for the rounding
    bool seen = false;
    for (auto it = std::lower_bound(by_x.begin(), by_x.end(), std::make_pair(centre.x - reach, std::size_t{0}));
         it != by_x.end() && it->first <= centre.x + reach && !seen; ++it) {
      seen = meanCornerDistance(c.corners, kept[it->second].corners) < limit;
    }
    if (seen) continue;
    const auto at = std::upper_bound(by_x.begin(), by_x.end(), std::make_pair(centre.x, kept.size()));
    by_x.insert(at, {centre.x, kept.size()});
    kept.push_back(c);
  }
  return kept;
}

}  // namespace airground::perception
