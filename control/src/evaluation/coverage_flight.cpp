#include "airground/control/evaluation/coverage_flight.h"

#include <algorithm>
#include <cmath>

#include "../validation.h"

namespace airground::control {

Result<FlightErrors> flyCoverage(const CoverageFlightParams& p) {
  if (Status s = detail::requirePositive("control_rate", p.control_rate); !s) return s.error();
  auto footprint = cameraFootprint(p.camera, p.altitude);
  if (!footprint) return footprint.error();
  auto plan = rectangleCoverage(p.area, *footprint, p.overlap);
  if (!plan) return plan.error();
  const std::vector<Eigen::Vector3d> waypoints = plan->waypoints(p.altitude);
  auto trajectory = WaypointTrajectory::create(waypoints, p.limits);
  if (!trajectory) return trajectory.error();
  auto model = QuadrotorModel::create(p.vehicle);
  if (!model) return model.error();
  auto controller = QuadrotorController::create(p.controller, p.vehicle);
  if (!controller) return controller.error();

  const double dt = 1.0 / p.control_rate;
  const int steps = static_cast<int>(std::ceil(trajectory->duration() / dt));
  QuadrotorState state;
  state.position = waypoints.front();
  FlightErrors out;
  out.waypoints = waypoints.size();
  double sum_squares = 0.0;
  for (int k = 0; k < steps; ++k) {
    const TrajectorySample ref = trajectory->sample(k * dt);
    auto control = controller->compute(state, {ref.position, ref.velocity, 0.0});
    if (!control) return control.error();
    auto next = model->step(state, control->input, {}, dt);
    if (!next) return next.error();
    state = *next;
    const Eigen::Vector3d error = state.position - trajectory->sample((k + 1) * dt).position;
    sum_squares += error.squaredNorm();
    out.max_position_error = std::max(out.max_position_error, error.norm());
    out.max_altitude_error = std::max(out.max_altitude_error, std::abs(error.z()));
  }
  out.simulated_seconds = steps * dt;
  out.rms_position_error = steps > 0 ? std::sqrt(sum_squares / steps) : 0.0;
  return out;
}

Result<GustResponse> flyGust(const GustParams& p) {
  for (Status s : {detail::requirePositive("control_rate", p.control_rate),
                   detail::requireNonNegative("start", p.start), detail::requireNonNegative("duration", p.duration),
                   detail::requirePositive("settle", p.settle),
                   detail::requirePositive("recovered_within", p.recovered_within),
                   detail::requireFinite("hover", p.hover), detail::requireFinite("force", p.force)})
    if (!s) return s.error();
  auto model = QuadrotorModel::create(p.vehicle);
  if (!model) return model.error();
  auto controller = QuadrotorController::create(p.controller, p.vehicle);
  if (!controller) return controller.error();

  const double dt = 1.0 / p.control_rate;
  const double gust_end = p.start + p.duration;
  const int steps = static_cast<int>(std::ceil((gust_end + p.settle) / dt));
  QuadrotorState state;
  state.position = p.hover;
  GustResponse out;
  double last_outside = gust_end;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    QuadrotorDisturbance gust;
    if (t >= p.start && t < gust_end) gust.force = p.force;
    auto control = controller->compute(state, {p.hover, Eigen::Vector3d::Zero(), 0.0});
    if (!control) return control.error();
    auto next = model->step(state, control->input, gust, dt);
    if (!next) return next.error();
    state = *next;
    const double error = (state.position - p.hover).norm();
    out.max_excursion = std::max(out.max_excursion, error);
    if (t + dt > gust_end && error >= p.recovered_within) last_outside = t + dt;
    out.final_error = error;
  }
  out.recovery_time = last_outside - gust_end;
  return out;
}

}  // namespace airground::control
