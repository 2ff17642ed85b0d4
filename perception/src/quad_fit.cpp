#include "airground/perception/quad_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "airground/perception/corner_refiner.h"

namespace airground::perception {

MarkerCandidate clockwiseCandidate(const std::vector<cv::Point2f>& quad, double side_px) {
  // Clockwise as seen in the image (y down), as OpenCV orders its candidates.
  MarkerCandidate candidate;
  candidate.side_px = side_px;
  for (int i = 0; i < 4; ++i) candidate.corners[i] = quad[i];
  const cv::Point2f d1 = candidate.corners[1] - candidate.corners[0];
  const cv::Point2f d2 = candidate.corners[2] - candidate.corners[0];
  if (d1.x * d2.y - d1.y * d2.x < 0) std::swap(candidate.corners[1], candidate.corners[3]);
  return candidate;
}

double quadMeanSide(const std::array<cv::Point2f, 4>& quad) {
  double perimeter = 0.0;
  for (int i = 0; i < 4; ++i) perimeter += cv::norm(quad[(i + 1) % 4] - quad[i]);
  return perimeter / 4.0;
}

bool insideImageBorder(const std::array<cv::Point2f, 4>& quad, cv::Size size, double distance_px) {
  for (const cv::Point2f& p : quad)
    if (p.x < distance_px || p.y < distance_px || p.x > size.width - 1 - distance_px ||
        p.y > size.height - 1 - distance_px)
      return false;
  return true;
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

namespace {

/// The shortest and the longest side of a quadrilateral.
std::pair<double, double> shortestAndLongestSide(const std::vector<cv::Point2f>& polygon) {
  double shortest = 1e30;
  double longest = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double side = cv::norm(polygon[(i + 1) % 4] - polygon[i]);
    shortest = std::min(shortest, side);
    longest = std::max(longest, side);
  }
  return {shortest, longest};
}

}  // namespace

bool isMarkerQuad(const std::vector<cv::Point2f>& polygon, double min_side_px,
                  double max_side_px, double min_side_ratio) {
  if (polygon.size() != 4 || !cv::isContourConvex(polygon)) return false;
  const auto [shortest, longest] = shortestAndLongestSide(polygon);
  return shortest >= min_side_px && longest <= max_side_px &&
         shortest >= min_side_ratio * longest;
}

bool isMarkerQuad(const std::vector<cv::Point2f>& polygon, const QuadSideWindow& window) {
  return isMarkerQuad(polygon, window.min_side_px, window.max_side_px, window.min_side_ratio);
}

std::string quadRejection(const std::vector<cv::Point2f>& polygon, const QuadSideWindow& window) {
  // The tests of isMarkerQuad, in its order.
  if (polygon.size() != 4) return std::to_string(polygon.size()) + " vertices";
  if (!cv::isContourConvex(polygon)) return "not convex";
  const auto [shortest, longest] = shortestAndLongestSide(polygon);
  std::ostringstream why;
  why.precision(3);
  if (shortest < window.min_side_px) {
    why << "side " << shortest << " px < " << window.min_side_px;
  } else if (longest > window.max_side_px) {
    why << "side " << longest << " px > " << window.max_side_px;
  } else if (shortest < window.min_side_ratio * longest) {
    why << "sides " << shortest / longest << " < " << window.min_side_ratio;
  }
  return why.str();
}

}  // namespace airground::perception
