#pragma once
// Frame transforms of DESIGN.md: I inertial (z up), B body (x forward, y left, z up),
// C camera (x right, y down, z optical axis), M marker. aTb is the pose of b in a, so a
// marker seen by the camera of a robot lies at ITM = ITB · BTC · CTM.
// Quaternions are Hamilton, (w, x, y, z) in this API; ViSP's vpQuaternionVector stores
// (x, y, z, w) and is converted only here.

#include <array>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

namespace airground::perception {

/// A Hamilton unit quaternion, scalar first.
struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// ITM = ITB · BTC · CTM: the marker's pose in the inertial frame.
vpHomogeneousMatrix markerInInertialFrame(const vpHomogeneousMatrix& iTb,
                                          const vpHomogeneousMatrix& bTc,
                                          const vpHomogeneousMatrix& cTm);

/// BTC of a camera looking straight down (the reference platform), at `offset_m` in B:
/// image top towards the body's x (forward), so C's x = −B's y, C's y = −B's x, C's z = −B's z.
vpHomogeneousMatrix downwardCameraInBody(const vpTranslationVector& offset_m = {});

vpQuaternionVector toVisp(const Quaternion& q);
Quaternion fromVisp(const vpQuaternionVector& q);

/// The rotation's quaternion, in the hemisphere w ≥ 0.
Quaternion quaternionOf(const vpRotationMatrix& R);
vpRotationMatrix rotationOf(const Quaternion& q);

/// The transform with translation t and rotation q.
vpHomogeneousMatrix poseOf(const vpTranslationVector& t, const Quaternion& q);

}  // namespace airground::perception
