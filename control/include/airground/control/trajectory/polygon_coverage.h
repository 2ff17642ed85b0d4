#pragma once
// Boustrophedon coverage of any simple polygon, convex or not: parallel lanes in a chosen
// direction, spaced by the footprint width times (1 − overlap ratio), each clipped to the
// part of the polygon its camera band sees. Alternate lanes are flown in opposite
// directions; a lane that crosses a concavity is split into several passes, flown in
// order. Fields2Cover's swath generator is the model; cells are not decomposed, so the
// transit between passes may cross outside the polygon (the UAV flies over it).

#include <Eigen/Core>

#include <vector>

#include "airground/control/geometry/polygon2d.h"
#include "airground/control/trajectory/coverage_waypoints.h"
#include "airground/core/result.h"

namespace airground::control {

struct PolygonCoverageParams {
  double direction = 0.0;      ///< lane direction in I [rad]
  double overlap_ratio = 0.1;  ///< share of footprint_across that neighbouring lanes overlap, [0, 1)
};

/// Lanes covering polygon (vertices in I, either winding, not closed: the last vertex joins
/// the first) with a footprint of footprint_across × footprint_along [m] aligned with the
/// lanes. Every point of the polygon lies in the footprint at some point of some lane.
/// Fails naming the argument for fewer than 3 vertices, non-finite or repeated vertices,
/// self-intersecting edges, zero area, or parameters out of range.
Result<CoveragePlan> polygonCoverage(const std::vector<Eigen::Vector2d>& polygon,
                                     double footprint_across, double footprint_along,
                                     const PolygonCoverageParams& params = {});

}  // namespace airground::control
