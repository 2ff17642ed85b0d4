#include "airground/control/quadrotor/saturation.h"

namespace airground::control {

Eigen::Vector3d saturate(const Eigen::Vector3d& lambda, double beta) {
  // Eq. 6: identity inside the ball of radius β, β·sgn(λ) element-wise outside it.
  if (lambda.norm() < beta) return lambda;
  return beta * lambda.unaryExpr([](double x) { return double((x > 0.0) - (x < 0.0)); });
}

}  // namespace airground::control
