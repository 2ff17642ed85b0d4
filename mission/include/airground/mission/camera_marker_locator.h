#pragma once
// The UAV's vision (paper section III-A-3): the robust marker detector with a = f·d/z at
// the camera's measured height, the pose CTM of each marker, and its position in I from the
// UAV's motion-capture pose and the calibrated BTC: ITM = ITB·BTC·CTM (eq. 8).

#include <memory>

#include "airground/core/result.h"
#include "airground/mission/marker_locator.h"
#include "airground/mission/visp_conversions.h"
#include "airground/mission/world.h"
#include "airground/perception/camera_model.h"
#include "airground/perception/robust_marker_detector.h"

namespace airground::mission {

struct CameraMarkerLocatorParams {
  /// The detector's expected side a = f·d/z follows the measured camera height z; it is
  /// re-set when z has moved by more than this fraction since (a by less than 2%: well
  /// inside the detector's side tolerance).
  double altitude_update_fraction = 0.02;
  /// Below this camera height (m) frames are not searched (the UAV on or near the floor).
  double min_altitude_m = 0.2;
  /// A sighting is kept only when this fraction of the marker's white margin lies inside
  /// the image on every side. Where the image border cuts the margin, the corner refiner
  /// has no outer edge to fit and the corners come out shrunk: the pose lands ~10% too far
  /// along the viewing ray (4 cm off, 9 cm below the floor in the default world). 0 keeps all.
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

  /// The camera height z the detector's a = f·d/z is set for now (m).
  double detectorAltitude() const { return *detector_params_.altitude_m; }

private:
  CameraMarkerLocator(perception::RobustMarkerDetectorParams detector_params, double margin_over_side,
                      perception::CameraModel camera, const Eigen::Isometry3d& b_T_c, CameraMarkerLocatorParams params);
  /// Whether the marker, its white margin included, lies inside the image (see params).
  bool marginInsideImage(const perception::MarkerDetection& d) const;
  void setDetectorAltitude(double altitude_m);

  perception::RobustMarkerDetectorParams detector_params_;  ///< altitude_m always set
  double margin_over_side_;  ///< the markers' white margin over their side
  std::unique_ptr<perception::RobustMarkerDetector> detector_;
  perception::CameraModel camera_;
  vpHomogeneousMatrix b_T_c_;
  CameraMarkerLocatorParams params_;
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
