#pragma once
// Unit-quaternion logarithm and hemisphere choice for the attitude controller (eq. 5).
// Quaternions are Hamilton, (w, x, y, z), as everywhere in airground.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace airground::control {

/// Vector part of ln(q) for a unit quaternion q = (cos(θ/2), sin(θ/2)·n): (θ/2)·n.
/// So 2·ln(q) is the rotation vector θ·n. Smooth at the identity (returns 0 there).
Eigen::Vector3d quaternionLog(const Eigen::Quaterniond& q);

/// Inverse of quaternionLog: exp((0, v)) = (cos‖v‖, sin‖v‖·v/‖v‖).
Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& v);

/// q or −q, whichever has w ≥ 0: the same rotation, taken the short way round (|θ| ≤ π).
Eigen::Quaterniond shortestHemisphere(const Eigen::Quaterniond& q);

}  // namespace airground::control
