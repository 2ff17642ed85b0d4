#include "airground/perception/candidate_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  // cv::connectedComponentsWithStats gives the same, but its statistics cost five times
  // the labelling itself; one pass over the labels computes the boxes and areas.
  const int n = cv::connectedComponents(dark, components.labels, 8, CV_32S);
  std::vector<int> x0(n, dark.cols), y0(n, dark.rows), x1(n, -1), y1(n, -1), area(n, 0);
  for (int r = 0; r < dark.rows; ++r) {
    const int* lab = components.labels.ptr<int>(r);
    for (int c = 0; c < dark.cols; ++c) {
      const int l = lab[c];
      if (l == 0) continue;
      ++area[l];
      x0[l] = std::min(x0[l], c);
      x1[l] = std::max(x1[l], c);
      y0[l] = std::min(y0[l], r);
      y1[l] = r;
    }
  }
  components.stats = cv::Mat::zeros(n, cv::CC_STAT_MAX, CV_32S);
  for (int l = 1; l < n; ++l) {
    int* st = components.stats.ptr<int>(l);
    st[cv::CC_STAT_LEFT] = x0[l];
    st[cv::CC_STAT_TOP] = y0[l];
    st[cv::CC_STAT_WIDTH] = x1[l] - x0[l] + 1;
    st[cv::CC_STAT_HEIGHT] = y1[l] - y0[l] + 1;
    st[cv::CC_STAT_AREA] = area[l];
  }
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

}  // namespace

ComponentMask isolateComponent(const DarkComponents& components, int label, int margin_px) {
  const cv::Rect box = components.box(label);
  ComponentMask out;
  out.offset = box.tl() - cv::Point(margin_px, margin_px);
  out.mask = cv::Mat::zeros(box.height + 2 * margin_px, box.width + 2 * margin_px, CV_8U);
  for (int r = 0; r < box.height; ++r) {
    const int* lab = components.labels.ptr<int>(box.y + r) + box.x;
    unsigned char* m = out.mask.ptr<unsigned char>(margin_px + r) + margin_px;
    for (int c = 0; c < box.width; ++c) m[c] = lab[c] == label ? 255 : 0;
  }
  return out;
}

MaskHoles findHoles(const cv::Mat& mask) {
  MaskHoles holes;
  std::vector<cv::Vec4i> hierarchy;
  std::vector<std::vector<cv::Point>> contours;
  // Two levels: outer outlines, and the holes inside them (each with its parent).
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0) {
      holes.outer.push_back(std::move(contours[i]));
      continue;
    }
    const cv::Rect box = cv::boundingRect(contours[i]);
    // The hole's contour runs on the mask pixels around it: one pixel each side.
    holes.extent_px.push_back(std::max(box.width, box.height) - 2);
    holes.contours.push_back(std::move(contours[i]));
  }
  return holes;
}

void dropThinWalledHoles(const cv::Mat& mask, MaskHoles& holes, double min_wall_px,
                         double max_extent_px) {
  if (!(min_wall_px > 0.0)) return;
  // Only holes that may be filled matter; without one, no distance transform is needed.
  if (std::none_of(holes.extent_px.begin(), holes.extent_px.end(),
                   [&](int extent) { return extent <= max_extent_px; })) {
    return;
  }
  const std::vector<double> wall = holeWallThickness(mask, holes);
  size_t kept = 0;
  for (size_t h = 0; h < wall.size(); ++h) {
    if (holes.extent_px[h] <= max_extent_px && wall[h] < min_wall_px) continue;
    if (kept != h) {
      holes.contours[kept] = std::move(holes.contours[h]);
      holes.extent_px[kept] = holes.extent_px[h];
    }
    ++kept;
  }
  holes.contours.resize(kept);
  holes.extent_px.resize(kept);
}

std::vector<double> holeWallThickness(const cv::Mat& mask, const MaskHoles& holes) {
  // Distance to the outside only: the holes count as inside.
  cv::Mat solid = mask.clone();
  cv::drawContours(solid, holes.contours, -1, cv::Scalar(255), cv::FILLED);
  cv::Mat distance;
  cv::distanceTransform(solid, distance, cv::DIST_L2, cv::DIST_MASK_5, CV_32F);
  std::vector<double> wall;
  wall.reserve(holes.contours.size());
  // A hole's contour runs on the mask pixels that bound it, the inner side of its wall.
  for (const std::vector<cv::Point>& hole : holes.contours) {
    float thinnest = std::numeric_limits<float>::max();
    for (const cv::Point& p : hole) thinnest = std::min(thinnest, distance.at<float>(p));
    wall.push_back(thinnest);
  }
  return wall;
}

void fillHoles(cv::Mat& mask, const MaskHoles& holes, double max_extent_px) {
  for (size_t i = 0; i < holes.contours.size(); ++i) {
    if (holes.extent_px[i] <= max_extent_px) {
      cv::drawContours(mask, holes.contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED);
    }
  }
}

ComponentMask cleanComponentMask(const DarkComponents& components, int label, int closing_px,
                                 int opening_px, double max_hole_extent_px,
                                 double min_hole_wall_px) {
  // The closing grows the shape by up to its radius before shrinking it back; a margin one
  // pixel wider keeps the ROI edge background, as findHoles needs.
  ComponentMask out = isolateComponent(components, label, closing_px / 2 + 1);
  if (closing_px > 1) cv::morphologyEx(out.mask, out.mask, cv::MORPH_CLOSE, disk(closing_px));
  if (max_hole_extent_px > 0.0) {
    MaskHoles holes = findHoles(out.mask);
    dropThinWalledHoles(out.mask, holes, min_hole_wall_px, max_hole_extent_px);
    fillHoles(out.mask, holes, max_hole_extent_px);
  }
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
                                                        double inlier_px,
                                                        const QuadSideWindow& window) {
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(outline, polygon, epsilon_px, true);
  for (double eps = 1.5 * epsilon_px; polygon.size() > 4 && eps <= max_epsilon_px; eps *= 1.5) {
    cv::approxPolyDP(outline, polygon, eps, true);
  }
  if (polygon.size() < 4) return std::nullopt;
  if (polygon.size() == 4) {
    std::vector<cv::Point2f> quad(polygon.begin(), polygon.end());
    if (isMarkerQuad(quad, window)) {
      // The vertices of an opened outline sit where the opening rounded the corners off, or
      // on what is left of a stroke next to a corner; its sides are the marker's straight
      // edges: refit them and intersect (stage 5's quad, not its polygon's vertices).
      const std::optional<std::vector<cv::Point2f>> refit = refitQuadSides(outline, quad, inlier_px);
      return refit && isMarkerQuad(*refit, window) ? *refit : quad;
    }
  }
  return fitQuadToOutline(outline, epsilon_px, inlier_px, window);
}

namespace {

double distanceToSegment(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  return cv::norm(p - (a + t * ab));
}

// One bit per outline point.
using PointSet = std::vector<std::uint64_t>;

// Outline points within inlier_px of the segment ab.
PointSet pointsNearSegment(const std::vector<cv::Point>& outline, const cv::Point& a,
                           const cv::Point& b, double inlier_px) {
  PointSet set((outline.size() + 63) / 64, 0);
  for (size_t i = 0; i < outline.size(); ++i) {
    if (distanceToSegment(outline[i], a, b) <= inlier_px) set[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  return set;
}

// Outline indices of the Douglas-Peucker polygon's vertices and of the simplified hull's,
// in outline order.
std::vector<int> quadVertexCandidates(const std::vector<cv::Point>& outline, double epsilon_px) {
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(outline, polygon, epsilon_px, true);
  std::vector<cv::Point> hull, hull_simplified;
  cv::convexHull(outline, hull);
  cv::approxPolyDP(hull, hull_simplified, epsilon_px, true);
  polygon.insert(polygon.end(), hull_simplified.begin(), hull_simplified.end());
  std::vector<int> indices;
  for (const cv::Point& v : polygon) {
    const auto it = std::find(outline.begin(), outline.end(), v);
    if (it != outline.end()) indices.push_back(static_cast<int>(it - outline.begin()));
  }
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  return indices;
}

}  // namespace

std::optional<std::vector<cv::Point2f>> fitQuadToOutline(const std::vector<cv::Point>& outline,
                                                         double epsilon_px, double inlier_px,
                                                         const QuadSideWindow& window) {
  constexpr size_t kMaxVertices = 16;  // beyond that the outline is no square
  const std::vector<int> vertex = quadVertexCandidates(outline, epsilon_px);
  const size_t n = vertex.size();
  if (n < 4 || n > kMaxVertices) return std::nullopt;
  // Outline points near each possible side, computed once per pair of vertices.
  std::vector<PointSet> near(n * n);
  auto nearSide = [&](size_t i, size_t j) -> const PointSet& {
    PointSet& set = near[i * n + j];
    if (set.empty()) set = pointsNearSegment(outline, outline[vertex[i]], outline[vertex[j]], inlier_px);
    return set;
  };
  // The four vertices, in outline order, whose marker-sized convex quad explains most of
  // the outline (a protruding stroke or blob gives a larger quad, or one whose sides miss
  // the square's outline).
  std::vector<double> length(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) length[i * n + j] = cv::norm(outline[vertex[i]] - outline[vertex[j]]);
  // isMarkerQuad on the precomputed lengths, for the up to 1820 quads of 16 vertices.
  auto markerSized = [&](const std::array<size_t, 4>& q) {
    double shortest = 1e30, longest = 0.0;
    int turns = 0;
    for (int c = 0; c < 4; ++c) {
      shortest = std::min(shortest, length[q[c] * n + q[(c + 1) % 4]]);
      longest = std::max(longest, length[q[c] * n + q[(c + 1) % 4]]);
      const cv::Point d1 = outline[vertex[q[(c + 1) % 4]]] - outline[vertex[q[c]]];
      const cv::Point d2 = outline[vertex[q[(c + 2) % 4]]] - outline[vertex[q[(c + 1) % 4]]];
      const long long cross = static_cast<long long>(d1.x) * d2.y - static_cast<long long>(d1.y) * d2.x;
      turns += cross > 0 ? 1 : cross < 0 ? -1 : 0;
    }
    return (turns == 4 || turns == -4) && shortest >= window.min_side_px &&
           longest <= window.max_side_px && shortest >= window.min_side_ratio * longest;
  };
  std::array<cv::Point, 4> best{};
  int best_support = -1;
  std::vector<cv::Point2f> quad(4);
  // A side outside the window rules out every quad that has it: test sides as the loops
  // add them.
  auto sideFits = [&](size_t a, size_t b) {
    const double d = length[a * n + b];
    return d >= window.min_side_px && d <= window.max_side_px;
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      if (!sideFits(i, j)) continue;
      for (size_t k = j + 1; k < n; ++k) {
        if (!sideFits(j, k)) continue;
        for (size_t l = k + 1; l < n; ++l) {
          const std::array<size_t, 4> q{i, j, k, l};
          if (!sideFits(k, l) || !sideFits(l, i) || !markerSized(q)) continue;
          const PointSet& s0 = nearSide(i, j);
          const PointSet& s1 = nearSide(j, k);
          const PointSet& s2 = nearSide(k, l);
          const PointSet& s3 = nearSide(i, l);
          int support = 0;
          for (size_t w = 0; w < s0.size(); ++w) {
            support += __builtin_popcountll(s0[w] | s1[w] | s2[w] | s3[w]);
          }
          if (support > best_support) {
            best_support = support;
            for (int c = 0; c < 4; ++c) best[c] = outline[vertex[q[c]]];
          }
        }
      }
    }
  if (best_support < 0) return std::nullopt;

  for (int c = 0; c < 4; ++c) quad[c] = cv::Point2f(best[c]);
  return refitQuadSides(outline, quad, inlier_px);
}

std::optional<std::vector<cv::Point2f>> refitQuadSides(const std::vector<cv::Point>& outline,
                                                       const std::vector<cv::Point2f>& quad,
                                                       double inlier_px) {
  if (quad.size() != 4) return std::nullopt;
  CornerRefinerParams fit;  // the refiner's robust line fit, on outline points
  std::array<Line2, 4> lines;
  for (int s = 0; s < 4; ++s) {
    const cv::Point2d from(quad[s]), to(quad[(s + 1) % 4]);
    const double length = cv::norm(to - from);
    if (!(length > 0.0)) return std::nullopt;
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
  std::vector<cv::Point2f> refit(4);
  for (int i = 0; i < 4; ++i) {
    const std::optional<cv::Point2d> corner = intersect(lines[(i + 3) % 4], lines[i]);
    if (!corner) return std::nullopt;
    refit[i] = cv::Point2f(*corner);
  }
  return refit;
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

bool isMarkerQuad(const std::vector<cv::Point2f>& polygon, const QuadSideWindow& window) {
  return isMarkerQuad(polygon, window.min_side_px, window.max_side_px, window.min_side_ratio);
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

namespace {

// What the pipeline needs at one scale a.
struct ScaleSettings {
  double a = 0.0;
  QuadSideWindow window;
  double min_area_px = 0.0;
  int closing_px = 1;
  cv::Mat opening;  // disk, or empty for none
  double max_hole_extent_px = 0.0;
  double min_hole_wall_px = 0.0;
  double epsilon_px = 0.0, max_epsilon_px = 0.0, inlier_px = 0.0;
};

// The scales whose shortest accepted side fits in max_side_px (the image's diagonal): a
// side given for another camera, or an altitude of a few millimetres, would otherwise
// build disks and windows larger than the image.
std::vector<ScaleSettings> scaleSettings(const RobustCandidateParams& params, double max_side_px) {
  std::vector<ScaleSettings> settings;
  const double t = params.side_tolerance;
  const int b = params.marker_bits;
  for (const double a : candidateScales(params.side_px, params.scale_spacing)) {
    const double module = a / b;
    ScaleSettings s;
    s.a = a;
    s.window = {a * (1.0 - t) - params.side_slack_px, a * (1.0 + t) + params.side_slack_px,
                params.min_side_ratio};
    if (s.window.min_side_px > max_side_px) break;  // the scales increase
    s.min_area_px = params.min_area_fraction * s.window.min_side_px * s.window.min_side_px;
    s.closing_px = oddKernelSize(params.closing_diameter_modules * module);
    const int opening_px = oddKernelSize(params.opening_diameter_modules * module);
    if (opening_px > 1) s.opening = disk(opening_px);
    // The code area spans (b-2) modules, √2 times that across a diagonal.
    if (params.fill_holes) {
      s.max_hole_extent_px = ((b - 2) * std::sqrt(2.0) + params.fill_hole_slack_modules) * module;
      s.min_hole_wall_px = params.min_hole_wall_modules * module;
    }
    s.epsilon_px = params.polygon_epsilon_fraction * a;
    s.max_epsilon_px = params.polygon_epsilon_max_fraction * a;
    s.inlier_px = params.quad_fit_inlier_modules * module;
    settings.push_back(std::move(s));
  }
  return settings;
}

// Largest city-block distance from a mask pixel to the background: at least the radius
// of the largest disk the mask holds (L1 ≥ L2), an upper bound on what survives an opening
// that is cheap to compute (integer, two passes).
double inscribedRadius(const cv::Mat& mask) {
  cv::Mat distance;
  cv::distanceTransform(mask, distance, cv::DIST_L1, 3, CV_8U);
  double max_distance = 0.0;
  cv::minMaxLoc(distance, nullptr, &max_distance);
  return max_distance;
}

// The shortcut for a clean marker: when the component has a single outline (holes do not
// change it) whose Douglas-Peucker polygon is a marker quad at the scale its perimeter
// suggests, and that scale fills every hole a larger one would, the opening would return
// that quad with rounded corners: take it as it is.
std::optional<MarkerCandidate> cleanQuad(const ComponentMask& alone, const MaskHoles& holes,
                                   const std::vector<ScaleSettings>& scales) {
  if (holes.outer.size() != 1) return std::nullopt;
  const std::vector<cv::Point>& outline = holes.outer.front();
  const double side = cv::arcLength(outline, true) / 4.0;
  const ScaleSettings* nearest = nullptr;
  for (const ScaleSettings& s : scales) {
    if (side >= s.window.min_side_px && side <= s.window.max_side_px &&
        (!nearest || std::abs(std::log(side / s.a)) < std::abs(std::log(side / nearest->a)))) {
      nearest = &s;
    }
  }
  if (!nearest) return std::nullopt;
  for (const int extent : holes.extent_px) {
    if (extent > nearest->max_hole_extent_px && extent <= scales.back().max_hole_extent_px) {
      return std::nullopt;  // that scale would not fill this hole: not the same mask
    }
  }
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(outline, polygon, nearest->epsilon_px, true);
  if (polygon.size() != 4) return std::nullopt;
  std::vector<cv::Point2f> quad;
  for (const cv::Point& v : polygon) quad.emplace_back(cv::Point2f(v + alone.offset));
  if (!isMarkerQuad(quad, nearest->window)) return std::nullopt;
  return toCandidate(quad, nearest->a);
}

// Whether every point of the outline (in mask coordinates) lies inside the quad.
bool outlineInsideQuad(const std::vector<cv::Point>& outline, cv::Point offset,
                       const std::array<cv::Point2f, 4>& quad) {
  const std::vector<cv::Point2f> polygon(quad.begin(), quad.end());
  return std::all_of(outline.begin(), outline.end(), [&](const cv::Point& p) {
    return cv::pointPolygonTest(polygon, cv::Point2f(p + offset), false) > 0.0;
  });
}

}  // namespace

std::vector<MarkerCandidate> detectCandidates(const cv::Mat& grey,
                                              const RobustCandidateParams& params,
                                              const MarkerCheck& is_marker) {
  const std::vector<ScaleSettings> scales = scaleSettings(params, std::hypot(grey.cols, grey.rows));
  if (scales.empty()) return {};
  const double smallest_module = scales.front().a / params.marker_bits;
  const int window = std::max(3, oddKernelSize(params.threshold_window_modules * smallest_module));

  // Stages 1-2 do not depend on the scale: once per image.
  const cv::Mat dark = thresholdDarkAdaptive(grey, window, params.threshold_offset);
  const DarkComponents components = labelDarkComponents(dark);

  int margin = 1;  // the closing's reach, plus the one background pixel findHoles needs
  bool closes = false;
  for (const ScaleSettings& s : scales) {
    margin = std::max(margin, s.closing_px / 2 + 1);
    closes = closes || s.closing_px > 1;
  }
  // The smallest scale's window admits every component a larger one does.
  const std::vector<int> labels = selectComponentsOfMarkerSize(
      components, scales.front().min_area_px, scales.front().window.min_side_px);

  std::vector<MarkerCandidate> candidates;
  // Stage 6's border rule, as each candidate is found (before anyone reads it).
  auto add = [&](const MarkerCandidate& c) {
    if (!insideImageBorder(c.corners, grey.size(), params.min_border_distance_px)) return false;
    candidates.push_back(c);
    return true;
  };
  // A component inside a confirmed marker is one of its code cells, or a piece of its
  // border that a threshold window narrower than the border left apart (a range's smallest
  // scale, for a large marker): markers do not nest, so it is not searched. Larger
  // components first, so that a marker is confirmed before what lies inside it.
  std::vector<int> by_size = labels;
  std::stable_sort(by_size.begin(), by_size.end(), [&](int l, int r) {
    return components.box(l).area() > components.box(r).area();
  });
  std::vector<std::array<cv::Point2f, 4>> markers;  // clean quads is_marker confirmed
  auto insideAMarker = [&](const ComponentMask& alone, const MaskHoles& holes) {
    return !holes.outer.empty() &&
           std::any_of(markers.begin(), markers.end(), [&](const auto& quad) {
             return outlineInsideQuad(holes.outer.front(), alone.offset, quad);
           });
  };
  // First pass, once per component: the component alone and its holes (without a closing
  // they do not depend on the scale), and the clean markers taken directly.
  struct Component {
    int label = 0;
    ComponentMask alone;
    MaskHoles holes;
  };
  std::vector<Component> searched;
  for (const int label : by_size) {
    Component c{label, isolateComponent(components, label, margin), {}};
    if (!closes) {
      c.holes = findHoles(c.alone.mask);
      if (insideAMarker(c.alone, c.holes)) continue;
      if (!params.fill_holes) c.holes.contours.clear(), c.holes.extent_px.clear();
      if (params.take_clean_quads_directly) {
        if (const std::optional<MarkerCandidate> direct = cleanQuad(c.alone, c.holes, scales)) {
          if (add(*direct) && is_marker && is_marker(*direct)) markers.push_back(direct->corners);
          continue;
        }
      }
    }
    searched.push_back(std::move(c));
  }
  // Second pass, the per-scale search. Markers are confirmed in the first pass only, and a
  // component inside one comes after it there (its box is smaller), so none is left here.
  for (Component& c : searched) {
    const int label = c.label;
    const ComponentMask& alone = c.alone;
    MaskHoles& holes = c.holes;  // thin-walled holes are dropped below
    const cv::Rect box = components.box(label);
    const int area = components.area(label);
    double radius = 1e9;
    if (!closes) {
      if (scales.size() > 1) {
        cv::Mat filled = alone.mask.clone();
        fillHoles(filled, holes, 1e9);
        radius = inscribedRadius(filled);
      }
      // The holes serve every scale: walls judged at the smallest module (the most holes
      // kept), so that larger scales still fill a superset, as the incremental filling needs.
      // Not for a component that cannot hold a marker even with every hole filled (the
      // scale loop below stops at once).
      if (radius + 1.5 >= 0.5 * scales.front().window.min_side_px) {
        dropThinWalledHoles(alone.mask, holes, scales.front().min_hole_wall_px,
                            scales.back().max_hole_extent_px);
      }
    }
    // Without a closing, the hole-filled mask only grows with the scale (larger scales
    // fill larger holes): fill incrementally, and reuse the opening's outlines while
    // neither the filled holes nor the disk change.
    cv::Mat filled = alone.mask.clone();
    double filled_up_to = -1.0;
    double filled_radius = scales.size() > 1 && holes.contours.empty() ? radius : -1.0;
    const cv::Mat* last_disk = nullptr;
    std::vector<std::vector<cv::Point>> outlines;
    for (const ScaleSettings& s : scales) {
      const double min_side = s.window.min_side_px;
      if (area < s.min_area_px || box.width < min_side || box.height < min_side) break;
      // A marker of side ≥ min_side holds a disk of radius about min_side/2 once its code
      // cells are filled; filling fewer holes only shrinks it (1.5 px: distance rounding).
      if (radius + 1.5 < 0.5 * min_side) break;
      ComponentMask mask{cv::Mat(), alone.offset};
      if (closes) {
        mask.mask = alone.mask.clone();
        if (s.closing_px > 1) cv::morphologyEx(mask.mask, mask.mask, cv::MORPH_CLOSE, disk(s.closing_px));
        if (s.max_hole_extent_px > 0.0) {
          MaskHoles closed_holes = findHoles(mask.mask);
          dropThinWalledHoles(mask.mask, closed_holes, s.min_hole_wall_px, s.max_hole_extent_px);
          fillHoles(mask.mask, closed_holes, s.max_hole_extent_px);
        }
        if (!s.opening.empty()) cv::morphologyEx(mask.mask, mask.mask, cv::MORPH_OPEN, s.opening);
        outlines = extractOutlines(mask);
      } else {
        bool grew = false;
        for (size_t h = 0; h < holes.contours.size(); ++h) {
          const int extent = holes.extent_px[h];
          if (extent > filled_up_to && extent <= s.max_hole_extent_px) {
            cv::drawContours(filled, holes.contours, static_cast<int>(h), cv::Scalar(255), cv::FILLED);
            grew = true;
          }
        }
        filled_up_to = std::max(filled_up_to, s.max_hole_extent_px);
        // The same bound on the mask as filled at this scale: a thin ring whose hole this
        // scale does not fill holds no marker-sized disk (larger scales may fill it).
        if (grew || filled_radius < 0.0) filled_radius = inscribedRadius(filled);
        if (filled_radius + 1.5 < 0.5 * min_side) continue;
        const bool same_disk = last_disk && last_disk->size() == s.opening.size();
        if (grew || !same_disk || outlines.empty()) {
          if (s.opening.empty()) mask.mask = filled;
          else cv::morphologyEx(filled, mask.mask, cv::MORPH_OPEN, s.opening);
          outlines = extractOutlines(mask);
        }
        last_disk = &s.opening;
      }
      for (const auto& outline : outlines) {
        const std::optional<std::vector<cv::Point2f>> quad =
            approximateQuad(outline, s.epsilon_px, s.max_epsilon_px, s.inlier_px, s.window);
        if (quad && isMarkerQuad(*quad, s.window)) add(toCandidate(*quad, s.a));
      }
    }
  }
  return candidates;
}

bool insideImageBorder(const std::array<cv::Point2f, 4>& quad, cv::Size size, double distance_px) {
  for (const cv::Point2f& p : quad)
    if (p.x < distance_px || p.y < distance_px || p.x > size.width - 1 - distance_px ||
        p.y > size.height - 1 - distance_px)
      return false;
  return true;
}

}  // namespace airground::perception
