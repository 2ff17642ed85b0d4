#pragma once
// What the UAV's vision gives the UAV node: the markers seen in one camera frame, each
// already placed in the inertial frame (ITM = ITB·BTC·CTM, paper eq. 8) from the UAV's
// motion-capture pose at the frame's time. The implementation owns the detector, the
// calibrated camera and BTC; it never knows where the markers truly are.

#include <vector>

#include <Eigen/Geometry>

#include "airground/mission/messages.h"

namespace airground::mission {

struct LocatedMarker {
  int id = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< ITM translation
  double distance_to_image_centre_px = 0.0;
  double reprojection_error_px = 0.0;
};

class MarkerLocator {
public:
  virtual ~MarkerLocator() = default;
  /// The markers in `frame`, seen with the body at `i_T_b` (the UAV's pose at frame time).
  virtual std::vector<LocatedMarker> locate(const CameraFrame& frame, const Eigen::Isometry3d& i_T_b) = 0;
};

}  // namespace airground::mission
