#include "airground/control/trajectory/polygon_coverage.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

#include "../validation.h"

namespace airground::control {
namespace {

using Interval = std::pair<double, double>;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

Status validatePolygon(const std::vector<Eigen::Vector2d>& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return makeError("polygon: needs at least 3 vertices, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!poly[i].allFinite()) return makeError("polygon[" + std::to_string(i) + "]: must be finite");
    if ((poly[i] - poly[(i + 1) % n]).norm() < 1e-12)
      return makeError("polygon[" + std::to_string(i) + "]: repeats the next vertex");
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segmentsIntersect(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]))
        return makeError("polygon: edges " + std::to_string(i) + " and " + std::to_string(j) +
                         " cross (the polygon must be simple)");
    }
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(poly[i], poly[(i + 1) % n]);
  if (std::abs(area2) < 1e-12) return makeError("polygon: has zero area");
  return okStatus();
}

// x of edge (a, b) at height y (the edge spans y).
double edgeXAt(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double y) {
  if (a.y() == b.y()) return a.x();
  return a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
}

// Exact x-extent of polygon ∩ {y0 ≤ y ≤ y1}, as disjoint sorted intervals. Between two
// consecutive event heights (band edges, vertices) no vertex lies inside the slab, so the
// slab holds trapezoids bounded by pairs of edges whose x-extent is attained at the slab's
// top or bottom.
std::vector<Interval> bandExtent(const std::vector<Eigen::Vector2d>& poly, double y0, double y1) {
  std::vector<double> events{y0, y1};
  for (const auto& v : poly)
    if (v.y() > y0 && v.y() < y1) events.push_back(v.y());
  std::sort(events.begin(), events.end());

  const std::size_t n = poly.size();
  std::vector<Interval> pieces;
  for (std::size_t e = 0; e + 1 < events.size(); ++e) {
    const double ya = events[e], yb = events[e + 1];
    if (yb - ya < 1e-12) continue;
    const double ym = 0.5 * (ya + yb);
    std::vector<std::pair<double, std::size_t>> crossings;  // (x at mid-height, edge)
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % n];
      if ((a.y() < ym) != (b.y() < ym)) crossings.emplace_back(edgeXAt(a, b, ym), i);
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      const std::size_t l = crossings[k].second, r = crossings[k + 1].second;
      const double xl = std::min(edgeXAt(poly[l], poly[(l + 1) % n], ya), edgeXAt(poly[l], poly[(l + 1) % n], yb));
      const double xr = std::max(edgeXAt(poly[r], poly[(r + 1) % n], ya), edgeXAt(poly[r], poly[(r + 1) % n], yb));
      pieces.emplace_back(xl, xr);
    }
  }
  std::sort(pieces.begin(), pieces.end());
  std::vector<Interval> merged;
  for (const Interval& p : pieces) {
    if (!merged.empty() && p.first <= merged.back().second + 1e-9)
      merged.back().second = std::max(merged.back().second, p.second);
    else
      merged.push_back(p);
  }
  return merged;
}

}  // namespace

Result<CoveragePlan> polygonCoverage(const std::vector<Eigen::Vector2d>& polygon, double across,
                                     double along, const PolygonCoverageParams& params) {
  if (Status s = validatePolygon(polygon); !s) return s.error();
  for (Status s : {detail::requirePositive("footprint_across", across),
                   detail::requirePositive("footprint_along", along),
                   detail::requireFinite("params.direction", params.direction),
                   detail::requireNonNegative("params.overlap_ratio", params.overlap_ratio)})
    if (!s) return s.error();
  if (params.overlap_ratio >= 1.0)
    return makeError("params.overlap_ratio: must be below 1, got " + detail::formatNumber(params.overlap_ratio));

  // Work in the lane frame, where lanes run along +x.
  const Eigen::Rotation2Dd to_lane(-params.direction);
  std::vector<Eigen::Vector2d> poly;
  poly.reserve(polygon.size());
  for (const auto& v : polygon) poly.push_back(to_lane * v);
  double y_min = poly[0].y(), y_max = poly[0].y();
  for (const auto& v : poly) y_min = std::min(y_min, v.y()), y_max = std::max(y_max, v.y());

  const double height = y_max - y_min;
  const double spacing = across * (1.0 - params.overlap_ratio);
  const int lanes = height <= across ? 1 : 1 + static_cast<int>(std::ceil((height - across) / spacing - 1e-9));

  CoveragePlan plan;
  plan.direction = params.direction;
  plan.footprint_across = across;
  plan.footprint_along = along;
  const Eigen::Rotation2Dd to_world(params.direction);
  for (int k = 0; k < lanes; ++k) {
    const double y = lanes == 1 ? 0.5 * (y_min + y_max)
                                : std::min(y_min + across / 2 + k * spacing, y_max - across / 2);
    std::vector<CoverageLane> passes;
    for (const Interval& extent : bandExtent(poly, y - across / 2, y + across / 2)) {
      // The footprint reaches along/2 ahead and behind, so the pass is inset by that much.
      double a = extent.first + along / 2, b = extent.second - along / 2;
      if (a > b) a = b = 0.5 * (extent.first + extent.second);
      passes.push_back({to_world * Eigen::Vector2d(a, y), to_world * Eigen::Vector2d(b, y)});
    }
    if (k % 2 == 1) {  // boustrophedon: every other lane flown backwards
      std::reverse(passes.begin(), passes.end());
      for (CoverageLane& p : passes) std::swap(p.start, p.end);
    }
    plan.lanes.insert(plan.lanes.end(), passes.begin(), passes.end());
  }
  return plan;
}

}  // namespace airground::control
