#include "airground/control/quadrotor/quaternion_log.h"

#include <cmath>

namespace airground::control {

Eigen::Vector3d quaternionLog(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  // ln q = (0, atan2(‖v‖, w)·v/‖v‖) for unit q; near the identity atan2(s, w)/s → 1/w.
  if (s < 1e-12) return v / q.w();
  return std::atan2(s, q.w()) / s * v;
}

Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& v) {
  const double a = v.norm();
  if (a < 1e-12) return Eigen::Quaterniond(1.0, v.x(), v.y(), v.z()).normalized();
  const Eigen::Vector3d u = std::sin(a) / a * v;
  return Eigen::Quaterniond(std::cos(a), u.x(), u.y(), u.z());
}

Eigen::Quaterniond shortestHemisphere(const Eigen::Quaterniond& q) {
  if (q.w() >= 0.0) return q;
  return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
}

}  // namespace airground::control
