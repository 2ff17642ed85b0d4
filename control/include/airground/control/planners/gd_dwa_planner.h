#pragma once
// Gradient-Descent DWA (Pousseur & Victorino, SAMCON 2022), the paper's eq. 10: the same
// window and prediction as DWA, but the three terms of eq. 9 become convex losses
//   L(v, ω) = α·heading_loss + δ·dist_loss + γ·velocity_loss
//   heading_loss  = ‖p(v, ω) − g‖² / (v_max·T)²  distance of the predicted position p to
//                   the goal g, taken at most v_max·T away and, when the goal's own bearing
//                   is blocked, moved onto the safe bearing φ_s
//   dist_loss     = (ω·T/2 − φ_s)²               angular gap between the predicted
//                   displacement's bearing (the arc's chord, ω·T/2) and φ_s, the safe
//                   direction in the scan nearest the goal's bearing (leaning toward
//                   straight ahead, see ahead_preference)
//   velocity_loss = ((v_max − v) / v_max)²
// minimised by projected gradient descent inside the window (analytic gradient, Armijo
// backtracking, in units of the window's grid cells, stopped when a step moves less than
// half a cell). Admissibility is checked on the result only; if it fails, v is lowered
// along the grid at the same ω, then the robot turns toward φ_s at the lowest v.
// Each loss evaluation and each admissibility test counts as one cost evaluation.

#include "airground/control/planners/local_planner.h"
#include "airground/core/result.h"

namespace airground::control {

struct GdDwaParams {
  double heading_weight = 1.0;   ///< α
  double distance_weight = 2.0;  ///< δ
  double velocity_weight = 0.3;  ///< γ
  /// Safe directions: a bearing is safe when the inflated disc can drive straight along it
  /// for min(safe_lookahead, goal distance) [m] without touching a return …
  double safe_lookahead = 1.0;
  /// … in a corridor this much wider on each side than the inflated disc [m] (keeps φ_s
  /// off obstacle edges while a gap of 2·(robot_radius + safety_margin + this) stays open).
  double safe_corridor_margin = 0.03;
  /// When the goal's bearing is blocked, φ_s minimises |φ − goal bearing| + this × |φ|:
  /// a preference for bearings near straight ahead that keeps the choice of side stable
  /// from one cycle to the next (the planner keeps no memory). At 1, every safe bearing
  /// between straight ahead and the goal costs the same and the one nearest straight ahead
  /// wins, so the robot keeps going round an obstacle instead of turning back toward the
  /// goal's side of it; this is what gets it out of dead ends and through offset passages.
  double ahead_preference = 1.0;
  int direction_bins = 360;      ///< resolution of the safe-direction search over the full turn
  int max_iterations = 12;       ///< projected-gradient iterations per cycle
  double initial_step = 64.0;    ///< first step length of the line search [grid cells² per loss unit]
};

class GdDwaPlanner final : public LocalPlanner {
public:
  /// Fails naming the field for invalid window parameters or GD-DWA parameters out of range.
  static Result<GdDwaPlanner> create(const DynamicWindowParams& window = {}, const GdDwaParams& params = {});

  const char* name() const override { return "gd-dwa"; }
  const GdDwaParams& params() const { return params_; }

  /// φ_s for a window and a goal in B: the goal's bearing when it is safe, else the safe
  /// bearing nearest to it (ties broken toward straight ahead), or NaN when every bearing
  /// is blocked.
  double safeDirection(const DynamicWindow& window, const Eigen::Vector2d& goal_in_body) const;

protected:
  Search search(const DynamicWindow& window, const Eigen::Vector2d& goal_in_body) const override;

private:
  GdDwaPlanner(const DynamicWindowParams& window, const GdDwaParams& params)
      : LocalPlanner(window), params_(params) {}
  GdDwaParams params_;
};

}  // namespace airground::control
