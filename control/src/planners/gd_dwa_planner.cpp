#include "airground/control/planners/gd_dwa_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../validation.h"

namespace airground::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The three losses of eq. 10 and their gradient at one (v, ω).
struct LossTerms {
  double value = 0.0;
  double d_v = 0.0;
  double d_omega = 0.0;
};

// Position after the horizon along the arc of (v, ω) is v·(S(ω), C(ω)) with
// S = sin(ωT)/ω, C = (1 − cos ωT)/ω; returns S, C and their ω-derivatives.
void arcFactors(double omega, double T, double& S, double& C, double& dS, double& dC) {
  const double x = omega * T;
  if (std::abs(x) < 1e-3) {  // series: the closed forms divide by ω
    S = T * (1.0 - x * x / 6.0);
    C = T * (x / 2.0 - x * x * x / 24.0);
    dS = -T * T * x / 3.0;
    dC = T * T * (0.5 - x * x / 8.0);
    return;
  }
  const double s = std::sin(x), c = std::cos(x);
  S = s / omega;
  C = (1.0 - c) / omega;
  dS = (x * c - s) / (omega * omega);
  dC = (x * s - (1.0 - c)) / (omega * omega);
}

}  // namespace

Result<GdDwaPlanner> GdDwaPlanner::create(const DynamicWindowParams& window, const GdDwaParams& p) {
  for (Status s : {validate(window), detail::requireNonNegative("gd_dwa.heading_weight", p.heading_weight),
                   detail::requireNonNegative("gd_dwa.distance_weight", p.distance_weight),
                   detail::requireNonNegative("gd_dwa.velocity_weight", p.velocity_weight),
                   detail::requirePositive("gd_dwa.safe_lookahead", p.safe_lookahead),
                   detail::requireNonNegative("gd_dwa.safe_corridor_margin", p.safe_corridor_margin),
                   detail::requirePositive("gd_dwa.initial_step", p.initial_step),
                   detail::requireNonNegative("gd_dwa.ahead_preference", p.ahead_preference)})
    if (!s) return s.error();
  if (p.direction_bins < 8) return makeError("gd_dwa.direction_bins: must be at least 8");
  if (p.max_iterations < 1) return makeError("gd_dwa.max_iterations: must be at least 1");
  return GdDwaPlanner(window, p);
}

double GdDwaPlanner::safeDirection(const DynamicWindow& window, const Eigen::Vector2d& goal) const {
  const int n = params_.direction_bins;
  const double bin = 2.0 * M_PI / n;
  auto index = [&](double angle) {  // bin of an angle in (−π, π]
    const int k = static_cast<int>(std::floor((wrapAngle(angle) + M_PI) / bin + 0.5));
    return ((k % n) + n) % n;
  };
  const double r = window.inflatedRadius() + params_.safe_corridor_margin;
  const double lookahead = std::min(params_.safe_lookahead, goal.norm());
  // A return at range ρ and bearing φ blocks the bearings within asin(r/ρ) of φ: a corridor
  // of half-width r along them would touch it.
  std::vector<char> blocked(n, 0);
  for (const Eigen::Vector2d& p : window.obstacles()) {
    const double rho = p.norm();
    if (rho > lookahead + r) continue;
    // Inside the margin, the whole half-plane toward the return is blocked.
    const double half = std::asin(std::min(1.0, r / rho));
    const double phi = std::atan2(p.y(), p.x());
    const int centre = index(phi);
    const int span = static_cast<int>(std::ceil(half / bin));
    for (int k = -span; k <= span; ++k) blocked[((centre + k) % n + n) % n] = 1;
  }
  // Nearest free bin to the goal's bearing, leaning toward straight ahead; exact ties go to
  // the side nearer straight ahead.
  const double goal_bearing = std::atan2(goal.y(), goal.x());
  const int g = index(goal_bearing);
  if (!blocked[g]) return goal_bearing;
  double best = kNaN, best_cost = std::numeric_limits<double>::infinity();
  for (int b = 0; b < n; ++b) {
    if (blocked[b]) continue;
    const double phi = wrapAngle(b * bin - M_PI);
    const double cost = std::abs(wrapAngle(phi - goal_bearing)) + params_.ahead_preference * std::abs(phi);
    if (cost < best_cost - 1e-12 || (cost < best_cost + 1e-12 && std::abs(phi) < std::abs(best))) {
      best_cost = cost;
      best = phi;
    }
  }
  return best;
}

LocalPlanner::Search GdDwaPlanner::search(const DynamicWindow& window, const Eigen::Vector2d& goal) const {
  const DynamicWindowParams& wp = window.params();
  const VelocityWindow& w = window.window();
  const double T = wp.horizon;
  const double v_max = wp.max_linear_speed;
  const double reach = v_max * T;
  // The goal as the heading loss sees it: at most one horizon's drive away, and moved onto
  // the safe bearing φ_s when its own bearing is blocked (φ_s is the goal's bearing when
  // that is free).
  const double phi_s = safeDirection(window, goal);
  const double bearing = std::isfinite(phi_s) ? phi_s : std::atan2(goal.y(), goal.x());
  const Eigen::Vector2d target = std::min(goal.norm(), reach) * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const double dist_weight = std::isfinite(phi_s) ? params_.distance_weight : 0.0;

  Search out;
  // Eq. 10 and its analytic gradient.
  auto loss = [&](double v, double omega) {
    ++out.evaluations;
    double S, C, dS, dC;
    arcFactors(omega, T, S, C, dS, dC);
    const Eigen::Vector2d e = v * Eigen::Vector2d(S, C) - target;
    const double h_scale = 1.0 / (reach * reach);
    LossTerms L;
    L.value = params_.heading_weight * e.squaredNorm() * h_scale;
    L.d_v = params_.heading_weight * 2.0 * e.dot(Eigen::Vector2d(S, C)) * h_scale;
    L.d_omega = params_.heading_weight * 2.0 * v * e.dot(Eigen::Vector2d(dS, dC)) * h_scale;
    if (dist_weight > 0.0) {
      const double gap = omega * T / 2.0 - phi_s;
      L.value += dist_weight * gap * gap;
      L.d_omega += dist_weight * gap * T;
    }
    const double slack = (v_max - v) / v_max;
    L.value += params_.velocity_weight * slack * slack;
    L.d_v += -params_.velocity_weight * 2.0 * slack / v_max;
    return L;
  };

  // Projected gradient descent in grid-cell units, starting from the current velocity
  // (the window's centre, clipped to the limits).
  const double sv = std::max(window.linearStep(), 1e-12), sw = std::max(window.angularStep(), 1e-12);
  auto project = [&](double& v, double& omega) {
    v = std::clamp(v, w.v_min, w.v_max);
    omega = std::clamp(omega, w.w_min, w.w_max);
  };
  double v = 0.5 * (w.v_min + w.v_max), omega = 0.5 * (w.w_min + w.w_max);
  LossTerms current = loss(v, omega);
  double step = params_.initial_step;
  for (int it = 0; it < params_.max_iterations; ++it) {
    const double gv = current.d_v * sv, gw = current.d_omega * sw;  // gradient per cell
    bool accepted = false;
    double moved = 0.0;
    for (int tries = 0; tries < 10 && !accepted; ++tries, step *= 0.5) {
      double nv = v - step * gv * sv, nw = omega - step * gw * sw;
      project(nv, nw);
      const double dv = (nv - v) / sv, dw = (nw - omega) / sw;
      moved = std::hypot(dv, dw);
      if (moved < 1e-9) break;  // at a constrained minimum
      const LossTerms next = loss(nv, nw);
      // Armijo condition along the projected step.
      if (next.value <= current.value + 1e-4 * (gv * dv + gw * dw)) {
        v = nv, omega = nw, current = next;
        accepted = true;
      }
    }
    if (!accepted || moved < 0.5) break;  // converged to within half a grid cell
    step *= 2.0;
  }

  // Admissibility on the result; if it fails, slow down along the grid at the same ω.
  auto admissible = [&](double cv, double cw) {
    ++out.evaluations;
    return window.isAdmissible(cv, window.freeLength(cv, cw));
  };
  for (double cv = v; cv >= w.v_min - 1e-12; cv -= sv) {
    if (admissible(cv, omega)) {
      out.found = true;
      out.command = {cv, omega};
      return out;
    }
    if (sv <= 1e-12) break;
  }
  // Then turn toward φ_s (or the goal) as slowly as the window allows.
  const double turn_to = std::isfinite(phi_s) ? phi_s : std::atan2(goal.y(), goal.x());
  for (double cw : {turn_to >= 0.0 ? w.w_max : w.w_min, turn_to >= 0.0 ? w.w_min : w.w_max}) {
    if (admissible(w.v_min, cw)) {
      out.found = true;
      out.command = {w.v_min, cw};
      return out;
    }
  }
  return out;
}

}  // namespace airground::control
