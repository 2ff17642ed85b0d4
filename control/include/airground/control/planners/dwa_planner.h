#pragma once
// The Dynamic Window Approach (Fox, Burgard & Thrun 1997), the paper's eq. 9: every (v, ω)
// of the window's grid is predicted, the admissible ones are scored with
//   G(v, ω) = α·heading + δ·dist + γ·velocity
// and the best is commanded. Cost: linear_samples × angular_samples evaluations per cycle,
// each a free-length test against every scan return.

#include "airground/control/planners/local_planner.h"
#include "airground/core/result.h"

namespace airground::control {

/// Weights and normalisation of eq. 9; each term lies in [0, 1].
struct DwaParams {
  double heading_weight = 1.0;   ///< α; heading = 1 − |bearing of the goal from the predicted pose| / π
  double distance_weight = 1.0;  ///< δ; dist = free arc length / clearance_cap
  double velocity_weight = 0.3;  ///< γ; velocity = v / max_linear_speed
};

class DwaPlanner final : public LocalPlanner {
public:
  /// Fails naming the field for invalid window parameters or a negative or non-finite weight.
  static Result<DwaPlanner> create(const DynamicWindowParams& window = {}, const DwaParams& params = {});

  const char* name() const override { return "dwa"; }
  const DwaParams& params() const { return params_; }

protected:
  Search search(const DynamicWindow& window, const Eigen::Vector2d& goal_in_body) const override;

private:
  DwaPlanner(const DynamicWindowParams& window, const DwaParams& params)
      : LocalPlanner(window), params_(params) {}
  DwaParams params_;
};

}  // namespace airground::control
