#include "airground/mission/world.h"

#include "airground/control/geometry/polygon2d.h"
#include "airground/mission/visp_conversions.h"
#include "airground/perception/frames.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace airground::mission {
namespace {

double signedDistanceToPolygon(const Polygon& polygon, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    d = std::min(d, control::distanceToSegment(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return contains(polygon, p) ? -d : d;
}

Polygon boxCorners(const Obstacle& box) {
  const Eigen::Rotation2Dd r(box.yaw);
  const Eigen::Vector2d h = box.size / 2.0;
  return {box.center + r * Eigen::Vector2d(-h.x(), -h.y()), box.center + r * Eigen::Vector2d(h.x(), -h.y()),
          box.center + r * Eigen::Vector2d(h.x(), h.y()), box.center + r * Eigen::Vector2d(-h.x(), h.y())};
}

}  // namespace

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
}

Eigen::Isometry3d downwardCameraPose(double height_below_body) {
  return toEigen(perception::downwardCameraInBody(vpTranslationVector(0.0, 0.0, -height_below_body)));
}

bool contains(const Polygon& polygon, const Eigen::Vector2d& p) { return control::pointInPolygon(polygon, p); }

double signedDistance(const Obstacle& obstacle, const Eigen::Vector2d& p) {
  switch (obstacle.shape) {
    case Obstacle::Shape::kCircle: return (p - obstacle.center).norm() - obstacle.radius;
    case Obstacle::Shape::kBox: return signedDistanceToPolygon(boxCorners(obstacle), p);
    case Obstacle::Shape::kPolygon: return signedDistanceToPolygon(obstacle.vertices, p);
  }
  return std::numeric_limits<double>::infinity();
}

Polygon outline(const Obstacle& obstacle, int segments) {
  switch (obstacle.shape) {
    case Obstacle::Shape::kCircle: {
      Polygon circle;
      for (int k = 0; k < segments; ++k) {
        const double a = 2.0 * M_PI * k / segments;
        circle.push_back(obstacle.center + obstacle.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      return circle;
    }
    case Obstacle::Shape::kBox: return boxCorners(obstacle);
    case Obstacle::Shape::kPolygon: return obstacle.vertices;
  }
  return {};
}

bool ErrorSources::anyOn() const {
  return intrinsics_focal > 0.0 || intrinsics_principal_point_px > 0.0 || extrinsics_rotation_deg > 0.0 ||
         extrinsics_translation_m > 0.0 || time_offset_s > 0.0 || time_jitter_s > 0.0 || image_noise.has_value() ||
         jpeg_quality.has_value() || print_scale > 0.0 || lighting_gradient > 0.0 || vignetting > 0.0 ||
         exposure_s.has_value() || rolling_shutter_s > 0.0;
}

std::string detectorProblem(const std::string& detector, const std::string& dictionary) {
  if (detector != "robust" && detector != "opencv" && detector != "apriltag")
    return "'" + detector + "' is not a detector (expected robust, opencv or apriltag)";
  if (detector == "apriltag" && dictionary.rfind("DICT_APRILTAG_", 0) != 0)
    return "apriltag reads AprilTag families only, and the world's marker_dictionary is " + dictionary +
           " (use e.g. DICT_APRILTAG_36h11)";
  return {};
}

}  // namespace airground::mission
