#include "airground/perception/candidate_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "airground/perception/corner_refiner.h"

namespace airground::perception {

double expectedMarkerSidePx(double focal_px, double marker_side_m, double altitude_m) {
  return focal_px * marker_side_m / altitude_m;  // paper, section III.A.3: a = f·d/z
}

cv::Mat thresholdDarkAdaptive(const cv::Mat& grey, int window_px, double offset) {
  cv::Mat dark;
  // THRESH_BINARY_INV: 255 where grey < local mean - offset, i.e. dark pixels.
  cv::adaptiveThreshold(grey, dark, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY_INV,
                        window_px, offset);
  return dark;
}

cv::Rect DarkComponents::box(int label) const {
  const int* s = stats.ptr<int>(label);
  return {s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH], s[cv::CC_STAT_HEIGHT]};
}

int DarkComponents::area(int label) const { return stats.ptr<int>(label)[cv::CC_STAT_AREA]; }

DarkComponents labelDarkComponents(const cv::Mat& dark) {
  DarkComponents components;
  cv::Mat centroids;
  cv::connectedComponentsWithStats(dark, components.labels, components.stats, centroids, 8,
                                   CV_32S);
  return components;
}

std::vector<int> selectComponentsOfMarkerSize(const DarkComponents& components,
                                              double min_area_px, double min_extent_px) {
  std::vector<int> selected;
  for (int label = 1; label < components.count(); ++label) {
    const cv::Rect box = components.box(label);
    if (components.area(label) >= min_area_px && box.width >= min_extent_px &&
        box.height >= min_extent_px) {
      selected.push_back(label);
    }
  }
  return selected;
}

int oddKernelSize(double diameter_px) {
  // Nearest odd integer: 2·round((d-1)/2) + 1.
  return std::max(1, 2 * static_cast<int>(std::lround((diameter_px - 1.0) / 2.0)) + 1);
}

namespace {

cv::Mat disk(int diameter_px) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(diameter_px, diameter_px));
}

// Fills the background regions of a binary mask that do not touch its edge.
void fillHoles(cv::Mat& mask) {
  cv::Mat outside = mask.clone();
  // The ROI margin guarantees (0,0) is background connected to the outside.
  cv::floodFill(outside, cv::Point(0, 0), cv::Scalar(255));
  mask |= ~outside;
}

}  // namespace

ComponentMask cleanComponentMask(const DarkComponents& components, int label, int closing_px,
                                 int opening_px, bool fill_holes) {
  const cv::Rect box = components.box(label);
  // The closing grows the shape by up to its radius before shrinking it back; a margin one
  // pixel wider keeps the ROI edge background, as fillHoles needs.
  const int margin = closing_px / 2 + 1;
  ComponentMask out;
  out.offset = box.tl() - cv::Point(margin, margin);
  out.mask = cv::Mat::zeros(box.height + 2 * margin, box.width + 2 * margin, CV_8U);
  for (int r = 0; r < box.height; ++r) {
    const int* lab = components.labels.ptr<int>(box.y + r) + box.x;
    unsigned char* m = out.mask.ptr<unsigned char>(margin + r) + margin;
    for (int c = 0; c < box.width; ++c) m[c] = lab[c] == label ? 255 : 0;
  }
  if (closing_px > 1) cv::morphologyEx(out.mask, out.mask, cv::MORPH_CLOSE, disk(closing_px));
  if (fill_holes) fillHoles(out.mask);
  if (opening_px > 1) cv::morphologyEx(out.mask, out.mask, cv::MORPH_OPEN, disk(opening_px));
  return out;
}

std::vector<std::vector<cv::Point>> extractOutlines(const ComponentMask& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, mask.offset);
  return contours;
}

std::optional<std::vector<cv::Point2f>> approximateQuad(const std::vector<cv::Point>& outline,
                                                        double epsilon_px, double max_epsilon_px,
                                                        double inlier_px) {
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(outline, polygon, epsilon_px, true);
  for (double eps = 1.5 * epsilon_px; polygon.size() > 4 && eps <= max_epsilon_px; eps *= 1.5) {
    cv::approxPolyDP(outline, polygon, eps, true);
  }
  if (polygon.size() == 4) return std::vector<cv::Point2f>(polygon.begin(), polygon.end());
  if (polygon.size() < 4) return std::nullopt;
  return fitQuadToOutline(outline, epsilon_px, inlier_px);
}

namespace {

double distanceToSegment(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  return cv::norm(p - (a + t * ab));
}

// Outline points within inlier_px of the quad's sides: how much of the outline it explains.
int outlineSupport(const std::vector<cv::Point>& outline, const std::array<cv::Point, 4>& q,
                   double inlier_px) {
  int support = 0;
  for (const cv::Point& p : outline) {
    for (int s = 0; s < 4; ++s) {
      if (distanceToSegment(p, q[s], q[(s + 1) % 4]) <= inlier_px) {
        ++support;
        break;
      }
    }
  }
  return support;
}

}  // namespace

std::optional<std::vector<cv::Point2f>> fitQuadToOutline(const std::vector<cv::Point>& outline,
                                                         double epsilon_px, double inlier_px) {
  constexpr size_t kMaxHullVertices = 10;  // beyond that the outline is no square
  std::vector<cv::Point> hull;
  cv::convexHull(outline, hull);
  std::vector<cv::Point> simplified;
  cv::approxPolyDP(hull, simplified, epsilon_px, true);
  const size_t n = simplified.size();
  if (n < 4 || n > kMaxHullVertices) return std::nullopt;
  // The four hull vertices whose quad explains most of the outline (a protruding stroke
  // tip would give a larger quad, but one whose sides miss the square's outline).
  std::array<cv::Point, 4> best{};
  int best_support = -1;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k)
        for (size_t l = k + 1; l < n; ++l) {
          const std::array<cv::Point, 4> q{simplified[i], simplified[j], simplified[k], simplified[l]};
          const int support = outlineSupport(outline, q, inlier_px);
          if (support > best_support) {
            best_support = support;
            best = q;
          }
        }

  CornerRefinerParams fit;  // the refiner's robust line fit, on outline points
  std::array<Line2, 4> lines;
  for (int s = 0; s < 4; ++s) {
    const cv::Point2d from(best[s]), to(best[(s + 1) % 4]);
    const double length = cv::norm(to - from);
    const cv::Point2d dir = (to - from) / length;
    std::vector<cv::Point2d> points;
    for (const cv::Point& p : outline) {
      const cv::Point2d d = cv::Point2d(p) - from;
      const double along = d.dot(dir) / length;
      if (along > 0.1 && along < 0.9 && std::abs(d.cross(dir)) <= inlier_px) points.push_back(p);
    }
    const std::optional<Line2> line = fitLineRobust(points, fit);
    if (!line) return std::nullopt;
    lines[s] = *line;
  }
  std::vector<cv::Point2f> quad(4);
  for (int i = 0; i < 4; ++i) {
    const std::optional<cv::Point2d> corner = intersect(lines[(i + 3) % 4], lines[i]);
    if (!corner) return std::nullopt;
    quad[i] = cv::Point2f(*corner);
  }
  return quad;
}

bool isMarkerQuad(const std::vector<cv::Point2f>& polygon, double min_side_px,
                  double max_side_px, double min_side_ratio) {
  if (polygon.size() != 4 || !cv::isContourConvex(polygon)) return false;
  double shortest = 1e30;
  double longest = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double side = cv::norm(polygon[(i + 1) % 4] - polygon[i]);
    shortest = std::min(shortest, side);
    longest = std::max(longest, side);
  }
  return shortest >= min_side_px && longest <= max_side_px &&
         shortest >= min_side_ratio * longest;
}

std::vector<double> candidateScales(const MarkerSideRange& range, double spacing) {
  if (range.max_px <= range.min_px) return {range.min_px};
  const double t = spacing;
  std::vector<double> scales;
  // First window starts at min_px; each next one starts where the previous ended.
  for (double a = range.min_px / (1.0 - t);; a *= (1.0 + t) / (1.0 - t)) {
    scales.push_back(a);
    if (a * (1.0 + t) >= range.max_px) break;
  }
  return scales;
}

namespace {

// Clockwise as seen in the image (y down), as OpenCV orders its candidates.
MarkerCandidate toCandidate(const std::vector<cv::Point2f>& quad, double side_px) {
  MarkerCandidate candidate;
  candidate.side_px = side_px;
  for (int i = 0; i < 4; ++i) candidate.corners[i] = quad[i];
  const cv::Point2f d1 = candidate.corners[1] - candidate.corners[0];
  const cv::Point2f d2 = candidate.corners[2] - candidate.corners[0];
  if (d1.x * d2.y - d1.y * d2.x < 0) std::swap(candidate.corners[1], candidate.corners[3]);
  return candidate;
}

}  // namespace

std::vector<MarkerCandidate> detectCandidates(const cv::Mat& grey,
                                              const RobustCandidateParams& params) {
  const std::vector<double> scales = candidateScales(params.side_px, params.scale_spacing);
  const double t = params.side_tolerance;
  const double smallest_module = scales.front() / params.marker_bits;
  const int window = std::max(3, oddKernelSize(params.threshold_window_modules * smallest_module));

  const cv::Mat dark = thresholdDarkAdaptive(grey, window, params.threshold_offset);
  const DarkComponents components = labelDarkComponents(dark);

  std::vector<MarkerCandidate> candidates;
  for (const double a : scales) {
    const double module = a / params.marker_bits;
    const double min_side = a * (1.0 - t) - params.side_slack_px;
    const double max_side = a * (1.0 + t) + params.side_slack_px;
    const std::vector<int> labels = selectComponentsOfMarkerSize(
        components, params.min_area_fraction * min_side * min_side, min_side);
    const int closing = oddKernelSize(params.closing_diameter_modules * module);
    const int opening = oddKernelSize(params.opening_diameter_modules * module);
    for (const int label : labels) {
      const ComponentMask mask =
          cleanComponentMask(components, label, closing, opening, params.fill_holes);
      for (const auto& outline : extractOutlines(mask)) {
        const std::optional<std::vector<cv::Point2f>> quad = approximateQuad(
            outline, params.polygon_epsilon_fraction * a, params.polygon_epsilon_max_fraction * a,
            params.quad_fit_inlier_modules * module);
        if (quad && isMarkerQuad(*quad, min_side, max_side, params.min_side_ratio)) {
          candidates.push_back(toCandidate(*quad, a));
        }
      }
    }
  }
  return candidates;
}

}  // namespace airground::perception
