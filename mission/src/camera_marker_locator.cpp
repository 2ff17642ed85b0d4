#include "airground/mission/camera_marker_locator.h"

#include <cstring>

#include "airground/perception/frames.h"
#include "airground/perception/marker_dictionary.h"
#include "airground/perception/robust_marker_detector.h"

namespace airground::mission {

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t) {
  vpHomogeneousMatrix m;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 3; ++c) m[r][c] = t.linear()(r, c);
    m[r][3] = t.translation()(r);
  }
  return m;
}

Eigen::Isometry3d toEigen(const vpHomogeneousMatrix& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = m[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
    t.translation()(r) = m[static_cast<unsigned>(r)][3];
  }
  return t;
}

vpCameraParameters cameraParameters(const CameraSpec& c) {
  vpCameraParameters cam;
  if (c.kud != 0.0 || c.kdu != 0.0) cam.initPersProjWithDistortion(c.px, c.py, c.u0, c.v0, c.kud, c.kdu);
  else cam.initPersProjWithoutDistortion(c.px, c.py, c.u0, c.v0);
  return cam;
}

Result<std::unique_ptr<CameraMarkerLocator>> CameraMarkerLocator::create(const World& world) {
  auto dictionary = perception::predefinedDictionary(world.marker_dictionary);
  if (!dictionary) return makeError("world field 'marker_dictionary': " + dictionary.error().message);
  perception::RobustMarkerDetectorParams p;
  p.dictionary = *dictionary;
  p.marker_side_m = world.markers.front().size;
  p.focal_px = 0.5 * (world.camera.px + world.camera.py);
  // z of the paper's a = f·d/z is the camera's height over the floor while covering.
  p.altitude_m = world.uav.coverage_altitude + world.camera.body_T_camera.translation().z();
  auto detector = perception::RobustMarkerDetector::create(p);
  if (!detector) return makeError("world field 'camera': " + detector.error().message);
  perception::CameraModel camera;
  camera.intrinsics = cameraParameters(world.camera);
  camera.width = static_cast<unsigned>(world.camera.width);
  camera.height = static_cast<unsigned>(world.camera.height);
  auto owned = std::make_unique<perception::RobustMarkerDetector>(std::move(*detector));
  owned->setPoseEstimation(camera, p.marker_side_m);
  return std::unique_ptr<CameraMarkerLocator>(
      new CameraMarkerLocator(std::move(owned), camera, world.camera.body_T_camera));
}

CameraMarkerLocator::CameraMarkerLocator(std::unique_ptr<perception::MarkerDetector> detector,
                                         perception::CameraModel camera, const Eigen::Isometry3d& b_T_c)
    : detector_(std::move(detector)), camera_(std::move(camera)), b_T_c_(toVisp(b_T_c)) {}

std::vector<LocatedMarker> CameraMarkerLocator::locate(const CameraFrame& frame, const Eigen::Isometry3d& i_T_b) {
  std::vector<LocatedMarker> located;
  if (frame.width == 0 || frame.height == 0 || frame.data.size() < std::size_t(frame.step) * frame.height) return located;
  image_.resize(frame.height, frame.width);
  for (std::uint32_t r = 0; r < frame.height; ++r)
    std::memcpy(image_[r], frame.data.data() + std::size_t(r) * frame.step, frame.width);
  detector_->detect(image_);
  const vpHomogeneousMatrix i_T_b_visp = toVisp(i_T_b);
  for (const auto& d : detector_->detections()) {
    if (!d.cMo) continue;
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
