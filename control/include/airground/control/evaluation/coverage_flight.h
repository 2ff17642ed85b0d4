#pragma once
// Closed-loop flights of the quadrotor model under the controller of eq. 5: the coverage
// trajectory of section III.A (waypoints → trapezoidal profiles → controller) and a
// hover disturbed by a lateral gust. Used by the tests and by `airground bench flight`.

#include <Eigen/Core>

#include "airground/control/quadrotor/quadrotor_controller.h"
#include "airground/control/quadrotor/quadrotor_model.h"
#include "airground/control/trajectory/coverage_waypoints.h"
#include "airground/control/trajectory/waypoint_trajectory.h"
#include "airground/core/result.h"

namespace airground::control {

struct CoverageFlightParams {
  RectangleArea area;                 ///< default 4 m × 4 m centred on the origin
  double altitude = 1.0;              ///< z_qd [m]
  CoverageCamera camera;              ///< gives the footprint at altitude
  double overlap = 0.1;               ///< δ_r [m]
  TrajectoryLimits limits;            ///< ε and the acceleration bound
  double control_rate = 500.0;        ///< controller and RK4 rate [Hz] (≥ 500)
  QuadrotorParams vehicle;
  QuadrotorControllerParams controller;
};

struct FlightErrors {
  double rms_position_error = 0.0;   ///< ‖ξ − ξ_d‖ RMS over the flight [m]
  double max_position_error = 0.0;   ///< [m]
  double max_altitude_error = 0.0;   ///< max |z − z_d| [m]
  double simulated_seconds = 0.0;    ///< length of the flight [s]
  std::size_t waypoints = 0;
};

/// Flies the coverage trajectory from rest at its first waypoint. Fails naming the
/// parameter when one is invalid or the state leaves the finite range.
Result<FlightErrors> flyCoverage(const CoverageFlightParams& params = {});

struct GustParams {
  Eigen::Vector3d hover{0.0, 0.0, 1.0};       ///< hover point [m]
  Eigen::Vector3d force{0.0, 0.5, 0.0};       ///< ζ_p during the gust [N] (lateral: along y)
  double start = 1.0;                         ///< [s]
  double duration = 0.5;                      ///< [s]
  double settle = 8.0;                        ///< simulated time after the gust [s]
  double recovered_within = 0.01;             ///< "back at hover" distance [m]
  double control_rate = 500.0;                ///< [Hz]
  QuadrotorParams vehicle;
  QuadrotorControllerParams controller;
};

struct GustResponse {
  double max_excursion = 0.0;     ///< max ‖ξ − hover‖ [m]
  double final_error = 0.0;       ///< ‖ξ − hover‖ at the end [m]
  double recovery_time = 0.0;     ///< after the gust ends, until the error stays below recovered_within [s]
};

Result<GustResponse> flyGust(const GustParams& params = {});

}  // namespace airground::control
