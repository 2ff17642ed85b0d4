#include "airground/mission/world.h"

#include "airground/control/geometry/polygon2d.h"
#include "airground/core/yaml_reader.h"
#include "airground/mission/visp_conversions.h"
#include "airground/perception/frames.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/render/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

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
         exposure_s.has_value() || rolling_shutter_s > 0.0 || marker_tilt_deg > 0.0;
}

MarkerPlacement markerPlacement(const World& world, std::size_t marker) {
  const MarkerSpec& m = world.markers.at(marker);
  MarkerPlacement p;
  p.centre = Eigen::Vector3d(m.position.x(), m.position.y(), 0.0);
  const double tilt_deg = world.error_sources.marker_tilt_deg;
  if (!(tilt_deg > 0.0)) return p;
  // The axis' direction from the seed and the marker's index alone: the same whatever
  // else the world turns on.
  std::mt19937_64 rng(world.seed ^ (0x7117ull + 0x9E3779B97F4A7C15ull * (marker + 1)));
  p.tilt_axis = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
  p.tilt = tilt_deg * M_PI / 180.0;
  // Resting on the floor by its lowest corner, as the renderer draws it.
  const double half = (1.0 + world.error_sources.print_scale) * (0.5 * m.size + m.margin);
  p.centre.z() = render::paperRestingHeight(p.tilt, p.tilt_axis, half);
  return p;
}

std::string detectorProblem(const std::string& detector, const std::string& dictionary) {
  if (std::find(std::begin(perception::kDetectorNames), std::end(perception::kDetectorNames), detector) ==
      std::end(perception::kDetectorNames))
    return quotedValue(detector) + " is not a detector (expected " + perception::kDetectorNamesText + ")";
  if (detector == "apriltag" && dictionary.rfind("DICT_APRILTAG_", 0) != 0)
    return "apriltag reads AprilTag families only, and the world's marker_dictionary is " + dictionary +
           " (use e.g. DICT_APRILTAG_36h11)";
  return {};
}

}  // namespace airground::mission
