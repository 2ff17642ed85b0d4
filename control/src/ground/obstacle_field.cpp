#include "airground/control/ground/obstacle_field.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "airground/control/geometry/polygon2d.h"

namespace airground::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double polygonSignedDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double d = kInf;
  for (std::size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, distanceToSegment(p, poly[i], poly[(i + 1) % poly.size()]));
  return pointInPolygon(poly, p) ? -d : d;
}

double polygonRaycast(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& o,
                      const Eigen::Vector2d& d) {
  double t = kInf;
  for (std::size_t i = 0; i < poly.size(); ++i)
    t = std::min(t, raySegmentRange(o, d, poly[i], poly[(i + 1) % poly.size()]));
  return t;
}

}  // namespace

std::vector<Eigen::Vector2d> BoxObstacle::corners() const {
  const Eigen::Rotation2Dd R(yaw);
  const double hx = half_size.x(), hy = half_size.y();
  return {centre + R * Eigen::Vector2d(-hx, -hy), centre + R * Eigen::Vector2d(hx, -hy),
          centre + R * Eigen::Vector2d(hx, hy), centre + R * Eigen::Vector2d(-hx, hy)};
}

double ObstacleField::signedDistance(const Eigen::Vector2d& p) const {
  double d = kInf;
  for (const auto& c : circles) d = std::min(d, (p - c.centre).norm() - c.radius);
  for (const auto& b : boxes) {
    // Box SDF in the box's frame.
    const Eigen::Vector2d q = (Eigen::Rotation2Dd(-b.yaw) * (p - b.centre)).cwiseAbs() - b.half_size;
    d = std::min(d, q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0));
  }
  for (const auto& poly : polygons) d = std::min(d, polygonSignedDistance(poly.vertices, p));
  return d;
}

double ObstacleField::raycast(const Eigen::Vector2d& o, const Eigen::Vector2d& dir, double max_range) const {
  double t = kInf;
  for (const auto& c : circles) {
    // Skip circles the ray cannot reach within max_range.
    if ((c.centre - o).norm() - c.radius > std::min(max_range, t)) continue;
    t = std::min(t, rayCircleRange(o, dir, c.centre, c.radius));
  }
  for (const auto& b : boxes) {
    if ((b.centre - o).norm() - b.half_size.norm() > std::min(max_range, t)) continue;
    t = std::min(t, polygonRaycast(b.corners(), o, dir));
  }
  for (const auto& poly : polygons) t = std::min(t, polygonRaycast(poly.vertices, o, dir));
  return t <= max_range ? t : kInf;
}

}  // namespace airground::control
