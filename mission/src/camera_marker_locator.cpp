#include "airground/mission/camera_marker_locator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "airground/perception/frames.h"
#include "airground/perception/marker_dictionary.h"

namespace airground::mission {

vpCameraParameters cameraParameters(const CameraSpec& c) {
  vpCameraParameters cam;
  if (c.kud != 0.0 || c.kdu != 0.0) cam.initPersProjWithDistortion(c.px, c.py, c.u0, c.v0, c.kud, c.kdu);
  else cam.initPersProjWithoutDistortion(c.px, c.py, c.u0, c.v0);
  return cam;
}

BelievedCamera believedCamera(const World& world) {
  BelievedCamera believed;
  believed.model.intrinsics = cameraParameters(world.camera);
  believed.model.width = static_cast<unsigned>(world.camera.width);
  believed.model.height = static_cast<unsigned>(world.camera.height);
  believed.body_T_camera = world.camera.body_T_camera;
  if (world.calibration) {
    if (world.calibration->camera) believed.model = *world.calibration->camera;
    if (world.calibration->body_T_camera) believed.body_T_camera = *world.calibration->body_T_camera;
  }
  return believed;
}

Result<std::unique_ptr<CameraMarkerLocator>> CameraMarkerLocator::create(const World& world,
                                                                         CameraMarkerLocatorParams params) {
  auto dictionary = perception::predefinedDictionary(world.marker_dictionary);
  if (!dictionary) return makeError("world field 'marker_dictionary': " + dictionary.error().message);
  if (!(params.min_altitude_m > 0.0) || !(params.altitude_update_fraction >= 0.0))
    return makeError("camera marker locator: min_altitude_m must be > 0 and altitude_update_fraction >= 0");
  const BelievedCamera believed = believedCamera(world);
  perception::RobustMarkerDetectorParams p;
  p.dictionary = *dictionary;
  p.marker_side_m = world.markers.front().size;
  p.focal_px = 0.5 * (believed.model.intrinsics.get_px() + believed.model.intrinsics.get_py());
  // Checked at the camera's height over the floor while covering; from then on z of the
  // paper's a = f·d/z is the height measured at each frame (locate()).
  p.altitude_m = world.uav.coverage_altitude + believed.body_T_camera.translation().z();
  auto detector = perception::RobustMarkerDetector::create(p);
  if (!detector) return makeError("world field 'camera': " + detector.error().message);
  return std::unique_ptr<CameraMarkerLocator>(
      new CameraMarkerLocator(std::move(p), world.markers.front().margin / world.markers.front().size, believed.model,
                              believed.body_T_camera, params));
}

CameraMarkerLocator::CameraMarkerLocator(perception::RobustMarkerDetectorParams detector_params,
                                         double margin_over_side, perception::CameraModel camera,
                                         const Eigen::Isometry3d& b_T_c, CameraMarkerLocatorParams params)
    : detector_params_(std::move(detector_params)), margin_over_side_(margin_over_side), camera_(std::move(camera)),
      b_T_c_(toVisp(b_T_c)), params_(params) {
  setDetectorAltitude(*detector_params_.altitude_m);
}

void CameraMarkerLocator::setDetectorAltitude(double altitude_m) {
  detector_params_.altitude_m = altitude_m;
  detector_ = std::make_unique<perception::RobustMarkerDetector>(detector_params_);  // stores parameters only
  detector_->setPoseEstimation(camera_, detector_params_.marker_side_m);
}

bool CameraMarkerLocator::marginInsideImage(const perception::MarkerDetection& d) const {
  double side = 0.0, border = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 4; ++k) {
    const vpImagePoint& c = d.corners[k];
    side += vpImagePoint::distance(c, d.corners[(k + 1) % 4]) / 4.0;
    border = std::min({border, c.get_u(), c.get_v(), camera_.width - 1.0 - c.get_u(), camera_.height - 1.0 - c.get_v()});
  }
  return border >= params_.margin_inside_image * margin_over_side_ * side;
}

std::vector<LocatedMarker> CameraMarkerLocator::locate(const CameraFrame& frame, const Eigen::Isometry3d& i_T_b) {
  std::vector<LocatedMarker> located;
  if (frame.width == 0 || frame.height == 0 || frame.data.size() < std::size_t(frame.step) * frame.height) return located;
  image_.resize(frame.height, frame.width);
  for (std::uint32_t r = 0; r < frame.height; ++r)
    std::memcpy(image_[r], frame.data.data() + std::size_t(r) * frame.step, frame.width);
  // a = f·d/z with z the camera's height over the floor (where the markers lie), measured.
  const double altitude = (i_T_b * toEigen(b_T_c_)).translation().z();
  if (altitude < params_.min_altitude_m) return located;
  if (std::abs(altitude - *detector_params_.altitude_m) > params_.altitude_update_fraction * *detector_params_.altitude_m)
    setDetectorAltitude(altitude);
  detector_->detect(image_);
  const vpHomogeneousMatrix i_T_b_visp = toVisp(i_T_b);
  for (const auto& d : detector_->detections()) {
    if (!d.cMo || !marginInsideImage(d)) continue;
    const vpHomogeneousMatrix i_T_m = perception::markerInInertialFrame(i_T_b_visp, b_T_c_, *d.cMo);
    LocatedMarker m;
    m.id = d.id;
    m.position = Eigen::Vector3d(i_T_m[0][3], i_T_m[1][3], i_T_m[2][3]);
    double u = 0.0, v = 0.0;
    for (const auto& c : d.corners) u += c.get_u() / 4.0, v += c.get_v() / 4.0;
    m.distance_to_image_centre_px = std::hypot(u - camera_.intrinsics.get_u0(), v - camera_.intrinsics.get_v0());
    m.reprojection_error_px = d.reprojection_error_px;
    located.push_back(m);
  }
  return located;
}

}  // namespace airground::mission
