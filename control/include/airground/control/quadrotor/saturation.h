#pragma once
// The saturation ς_β of the paper's eq. 6, used by the position controller (eq. 5).

#include <Eigen/Core>

namespace airground::control {

/// ς_β(λ) of eq. 6, exactly as written: λ when ‖λ‖ < β, otherwise β·sgn(λ) with sgn taken
/// element-wise (so a saturated output has every non-zero component at ±β and its norm can
/// reach β·√3; sgn(0) = 0). β must be positive; a non-finite λ gives a non-finite result,
/// so callers validate their inputs first.
Eigen::Vector3d saturate(const Eigen::Vector3d& lambda, double beta);

}  // namespace airground::control
