#include "airground/live/body_pose_interpolation.h"

#include <Eigen/Geometry>

#include "airground/perception/frames.h"

namespace airground::live {

namespace {

Eigen::Quaterniond eigenRotation(const vpHomogeneousMatrix& T) {
  const perception::Quaternion q = perception::quaternionOf(T.getRotationMatrix());
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

}  // namespace

vpHomogeneousMatrix interpolateBodyPose(const TimedBodyPose& a, const TimedBodyPose& b, double t) {
  const double w = (t - a.t_s) / (b.t_s - a.t_s);
  const vpTranslationVector ta = a.iTb.getTranslationVector();
  const vpTranslationVector tb = b.iTb.getTranslationVector();
  const Eigen::Quaterniond q = eigenRotation(a.iTb).slerp(w, eigenRotation(b.iTb));
  return perception::poseOf(vpTranslationVector((1 - w) * ta[0] + w * tb[0], (1 - w) * ta[1] + w * tb[1],
                                                 (1 - w) * ta[2] + w * tb[2]),
                            perception::Quaternion{q.w(), q.x(), q.y(), q.z()});
}

}  // namespace airground::live
