#include "airground/perception/frames.h"

#include <cmath>

namespace airground::perception {

vpHomogeneousMatrix markerInInertialFrame(const vpHomogeneousMatrix& iTb,
                                          const vpHomogeneousMatrix& bTc,
                                          const vpHomogeneousMatrix& cTm) {
  return iTb * bTc * cTm;
}

vpHomogeneousMatrix downwardCameraInBody(const vpTranslationVector& offset_m) {
  vpRotationMatrix bRc;  // columns: C's axes written in B
  bRc[0][0] = 0.0;  bRc[0][1] = -1.0; bRc[0][2] = 0.0;
  bRc[1][0] = -1.0; bRc[1][1] = 0.0;  bRc[1][2] = 0.0;
  bRc[2][0] = 0.0;  bRc[2][1] = 0.0;  bRc[2][2] = -1.0;
  return vpHomogeneousMatrix(offset_m, bRc);
}

vpQuaternionVector toVisp(const Quaternion& q) { return vpQuaternionVector(q.x, q.y, q.z, q.w); }

Quaternion fromVisp(const vpQuaternionVector& q) { return {q.w(), q.x(), q.y(), q.z()}; }

Quaternion quaternionOf(const vpRotationMatrix& R) {
  Quaternion q = fromVisp(vpQuaternionVector(R));
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};  // q and −q are the same rotation
  return q;
}

vpRotationMatrix rotationOf(const Quaternion& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return vpRotationMatrix(toVisp({q.w / n, q.x / n, q.y / n, q.z / n}));
}

vpHomogeneousMatrix poseOf(const vpTranslationVector& t, const Quaternion& q) {
  return vpHomogeneousMatrix(t, rotationOf(q));
}

}  // namespace airground::perception
