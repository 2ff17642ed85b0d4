#pragma once
// The UAV's vision (paper section III-A-3): the robust marker detector with a = f·d/z at
// the coverage altitude, the pose CTM of each marker, and its position in I from the
// UAV's motion-capture pose and the calibrated BTC: ITM = ITB·BTC·CTM (eq. 8).

#include <memory>

#include "airground/core/result.h"
#include "airground/mission/marker_locator.h"
#include "airground/mission/world.h"
#include "airground/perception/camera_model.h"
#include "airground/perception/marker_detector.h"

namespace airground::mission {

class CameraMarkerLocator final : public MarkerLocator {
public:
  /// From what the UAV is told: the calibrated camera and BTC, the dictionary and marker
  /// side, and its coverage altitude. Fails naming the world field the detector refuses.
  static Result<std::unique_ptr<CameraMarkerLocator>> create(const World& world);

  std::vector<LocatedMarker> locate(const CameraFrame& frame, const Eigen::Isometry3d& i_T_b) override;

private:
  CameraMarkerLocator(std::unique_ptr<perception::MarkerDetector> detector, perception::CameraModel camera,
                      const Eigen::Isometry3d& b_T_c);

  std::unique_ptr<perception::MarkerDetector> detector_;
  perception::CameraModel camera_;
  vpHomogeneousMatrix b_T_c_;
  vpImage<unsigned char> image_;  ///< reused from frame to frame
};

/// ViSP ↔ Eigen at the perception boundary.
vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t);
Eigen::Isometry3d toEigen(const vpHomogeneousMatrix& t);

/// The world camera's intrinsics as ViSP's camera (with kud/kdu when it has distortion).
vpCameraParameters cameraParameters(const CameraSpec& camera);

}  // namespace airground::mission
