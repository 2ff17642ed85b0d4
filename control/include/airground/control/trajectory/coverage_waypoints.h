#pragma once
// Coverage of a rectangle L_x × L_y centred on p_c by the downward camera (paper section
// III.A.1): the footprint l = z·r/(f·D) and the meeting points ξ_mi with overlap δ_r.

#include <Eigen/Core>

#include <vector>

#include "airground/core/result.h"

namespace airground::control {

/// The downward camera as the footprint formula sees it. Defaults: a QVGA (320×240) camera
/// with f·D = 320 px, a ≈ 53° horizontal field of view, like the AR.Drone 2.0's bottom
/// camera streamed at 320×240.
struct CoverageCamera {
  double resolution_x = 320.0;         ///< r_x [px]
  double resolution_y = 240.0;         ///< r_y [px]
  double focal_length = 2.0e-3;        ///< f [m]
  double pixels_per_metre_x = 1.6e5;   ///< D_x [px/m] on the sensor
  double pixels_per_metre_y = 1.6e5;   ///< D_y [px/m] on the sensor
};

/// Ground rectangle seen by the camera, l_x along I's x and l_y along I's y (the UAV holds
/// yaw 0 with the image x axis along I's x).
struct CameraFootprint {
  double length_x = 0.0;  ///< l_x [m]
  double length_y = 0.0;  ///< l_y [m]
};

/// l_x = z·r_x/(f·D_x), l_y = z·r_y/(f·D_y). Fails naming the field when a value is not
/// positive and finite.
Result<CameraFootprint> cameraFootprint(const CoverageCamera& camera, double altitude);

/// One straight pass of the camera: the UAV flies from start to end (I, metres) and images
/// a band of width footprint_across centred on the pass.
struct CoverageLane {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
};

/// Lanes in flying order, and the footprint they were planned for.
struct CoveragePlan {
  std::vector<CoverageLane> lanes;
  double direction = 0.0;         ///< lane direction in I [rad] (the travel direction of lane 0)
  double footprint_across = 0.0;  ///< footprint side perpendicular to the lanes [m]
  double footprint_along = 0.0;   ///< footprint side along the lanes [m]

  /// The meeting points: each lane's start then end, at the given altitude.
  std::vector<Eigen::Vector3d> waypoints(double altitude) const;
};

/// The area of the paper's section III.A.1.
struct RectangleArea {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< p_c [m]
  double length_x = 4.0;                             ///< L_x [m]
  double length_y = 4.0;                             ///< L_y [m]
};

/// The paper's meeting points ξ_mi, i = 0..n: lanes along y at x = c_x − L_x/2 + l_x/2 +
/// k·(l_x − δ_r), k = 0, 1, …; even i at y = c_y − L_y/2 + l_y/2, odd i at y = c_y + L_y/2 −
/// l_y/2. As written, every lane is flown from low to high y (ξ_m(2k+1) → ξ_m(2k+2) is a
/// diagonal back to the low edge). n is the smallest that covers L_x; the last lane is put
/// at the far edge x = c_x + L_x/2 − l_x/2 instead of beyond it. An axis shorter than its
/// footprint gets a single lane (or point) on the centre line. Requires 0 ≤ δ_r < l_x.
Result<CoveragePlan> rectangleCoverage(const RectangleArea& area, const CameraFootprint& footprint,
                                       double overlap);

}  // namespace airground::control
