#include "airground/mission/camera_marker_locator.h"

#include <cmath>
#include <cstring>
#include <utility>

#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/robust_marker_detector.h"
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
  // The error sources on what the UAV believes (world.h ErrorSources), off at 0.
  const ErrorSources& e = world.error_sources;
  if (e.intrinsics_focal > 0.0 || e.intrinsics_principal_point_px > 0.0) {
    vpCameraParameters& k = believed.model.intrinsics;
    const double px = k.get_px() * (1.0 + e.intrinsics_focal), py = k.get_py() * (1.0 + e.intrinsics_focal);
    const double u0 = k.get_u0() + e.intrinsics_principal_point_px, v0 = k.get_v0() + e.intrinsics_principal_point_px;
    switch (k.get_projModel()) {
      case vpCameraParameters::perspectiveProjWithDistortion:
        k.initPersProjWithDistortion(px, py, u0, v0, k.get_kud(), k.get_kdu());
        break;
      case vpCameraParameters::ProjWithKannalaBrandtDistortion:
        k.initProjWithKannalaBrandtDistortion(px, py, u0, v0, k.getKannalaBrandtDistortionCoefficients());
        break;
      default:
        k.initPersProjWithoutDistortion(px, py, u0, v0);
    }
  }
  if (e.extrinsics_rotation_deg > 0.0 || e.extrinsics_translation_m > 0.0) {
    Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
    error.linear() = Eigen::AngleAxisd(e.extrinsics_rotation_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    error.translation() = Eigen::Vector3d(e.extrinsics_translation_m, 0.0, 0.0);
    believed.body_T_camera = believed.body_T_camera * error;
  }
  return believed;
}

Result<std::unique_ptr<CameraMarkerLocator>> CameraMarkerLocator::create(const World& world,
                                                                         CameraMarkerLocatorParams params) {
  auto dictionary = perception::predefinedDictionary(world.marker_dictionary);
  if (!dictionary) return makeError("world field 'marker_dictionary': " + dictionary.error().message);
  if (!(params.min_altitude_m > 0.0))
    return makeError("camera marker locator: min_altitude_m must be > 0");
  const BelievedCamera believed = believedCamera(world);
  perception::RobustMarkerDetectorParams p;
  p.dictionary = *dictionary;
  p.marker_side_m = world.markers.front().size;
  p.focal_px = 0.5 * (believed.model.intrinsics.get_px() + believed.model.intrinsics.get_py());
  // Checked at the camera's height over the floor while covering; from then on z of the
  // paper's a = f·d/z is the height measured at each frame, given with it (locate()).
  p.altitude_m = world.uav.coverage_altitude + believed.body_T_camera.translation().z();
  std::unique_ptr<perception::MarkerDetector> detector;
  if (world.mission.detector == "robust") {
    auto robust = perception::RobustMarkerDetector::create(p);
    if (!robust) return makeError("world field 'camera': " + robust.error().message);
    detector = std::make_unique<perception::RobustMarkerDetector>(std::move(*robust));
  } else {
    // The baselines of the paper's Table I: they take no expected side.
    if (const std::string problem = detectorProblem(world.mission.detector, world.marker_dictionary); !problem.empty())
      return makeError("world field 'mission.detector': " + problem);
    perception::DetectorChoice choice;
    choice.detector = world.mission.detector;
    choice.dictionary = world.marker_dictionary;
    auto baseline = perception::makeMarkerDetector(choice);
    if (!baseline) return makeError("world field 'mission.detector': " + baseline.error().message);
    detector = std::move(*baseline);
  }
  perception::MarkerLocalizerParams lp;
  lp.camera = believed.model;
  lp.marker_side_m = p.marker_side_m;
  lp.focal_px = p.focal_px;
  lp.bTc = toVisp(believed.body_T_camera);
  lp.margin_over_side = world.markers.front().margin / world.markers.front().size;
  lp.margin_inside_image = params.margin_inside_image;
  auto localizer = perception::MarkerLocalizer::create(std::move(detector), std::move(lp));
  if (!localizer) return makeError("camera marker locator: " + localizer.error().message);
  return std::unique_ptr<CameraMarkerLocator>(new CameraMarkerLocator(std::move(*localizer), params));
}

CameraMarkerLocator::CameraMarkerLocator(perception::MarkerLocalizer localizer, CameraMarkerLocatorParams params)
    : localizer_(std::move(localizer)), params_(params) {}

std::vector<LocatedMarker> CameraMarkerLocator::locate(const CameraFrame& frame, const Eigen::Isometry3d& i_T_b) {
  std::vector<LocatedMarker> located;
  // A frame that does not hold its rows (from a bus: anything may come) is no frame.
  if (frame.width == 0 || frame.height == 0 || frame.step < frame.width ||
      frame.data.size() < std::size_t(frame.step) * frame.height)
    return located;
  image_.resize(frame.height, frame.width);
  for (std::uint32_t r = 0; r < frame.height; ++r)
    std::memcpy(image_[r], frame.data.data() + std::size_t(r) * frame.step, frame.width);
  perception::FrameContext context;
  context.iTb = toVisp(i_T_b);
  // a = f·d/z with z the camera's height over the floor (where the markers lie), measured.
  const vpHomogeneousMatrix i_T_c = *context.iTb * *localizer_.params().bTc;
  context.camera_height_m = i_T_c[2][3];
  if (*context.camera_height_m < params_.min_altitude_m) return located;
  last_expected_sides_ = localizer_.expectedSides(context);
  for (const perception::LocalizedMarker& m : localizer_.localize(image_, context)) {
    if (!m.iTm) continue;  // no pose
    LocatedMarker l;
    l.id = m.detection.id;
    l.position = Eigen::Vector3d((*m.iTm)[0][3], (*m.iTm)[1][3], (*m.iTm)[2][3]);
    l.distance_to_image_centre_px = m.distance_to_image_centre_px;
    l.reprojection_error_px = m.detection.reprojection_error_px;
    located.push_back(l);
  }
  return located;
}

}  // namespace airground::mission
