#pragma once
// The UAV's vision (paper section III-A-3): perception's MarkerLocalizer with the robust
// marker detector, given a = f·d/z at the camera's measured height with every frame, the
// pose CTM of each marker, and its position in I from the UAV's motion-capture pose and the
// calibrated BTC: ITM = ITB·BTC·CTM (eq. 8).

#include <memory>
#include <optional>

#include "airground/core/result.h"
#include "airground/mission/marker_locator.h"
#include "airground/mission/visp_conversions.h"
#include "airground/mission/world.h"
#include "airground/perception/camera_model.h"
#include "airground/perception/marker_localizer.h"

namespace airground::mission {

struct CameraMarkerLocatorParams {
  /// Below this camera height (m) frames are not searched (the UAV on or near the floor).
  double min_altitude_m = 0.2;
  /// A sighting is kept only when this fraction of the marker's white margin lies inside
  /// the image on every side (perception's MarkerLocalizerParams::margin_inside_image: where
  /// the image border cuts the margin the pose lands too far along the ray). 0 keeps all.
  double margin_inside_image = 1.0;
};

class CameraMarkerLocator final : public MarkerLocator {
public:
  /// From what the UAV is told: the calibrated camera and BTC (believedCamera), the
  /// dictionary and marker side, and its coverage altitude. Fails naming the world field
  /// the detector refuses.
  static Result<std::unique_ptr<CameraMarkerLocator>> create(const World& world,
                                                             CameraMarkerLocatorParams params = {});

  std::vector<LocatedMarker> locate(const CameraFrame& frame, const Eigen::Isometry3d& i_T_b) override;

  /// The sides [a, a], a = f·d/z in pixels, the detector was given with the last frame searched.
  std::optional<perception::MarkerSideRange> lastExpectedSides() const { return last_expected_sides_; }

private:
  CameraMarkerLocator(perception::MarkerLocalizer localizer, CameraMarkerLocatorParams params);

  perception::MarkerLocalizer localizer_;
  CameraMarkerLocatorParams params_;
  std::optional<perception::MarkerSideRange> last_expected_sides_;
  vpImage<unsigned char> image_;  ///< reused from frame to frame
};

/// The world camera's intrinsics as ViSP's camera (with kud/kdu when it has distortion).
vpCameraParameters cameraParameters(const CameraSpec& camera);

/// The camera the UAV's vision believes in.
struct BelievedCamera {
  perception::CameraModel model;    ///< intrinsics and distortion
  Eigen::Isometry3d body_T_camera;  ///< BTC
};

/// The world's `calibration` files where it names them (the camera file, the extrinsics
/// file, each on its own), else the twin's true camera and mounting (`camera`).
BelievedCamera believedCamera(const World& world);

}  // namespace airground::mission
