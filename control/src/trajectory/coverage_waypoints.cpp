#include "airground/control/trajectory/coverage_waypoints.h"

#include <algorithm>
#include <cmath>

#include "../validation.h"

namespace airground::control {

Result<CameraFootprint> cameraFootprint(const CoverageCamera& c, double altitude) {
  for (Status s : {detail::requirePositive("camera.resolution_x", c.resolution_x),
                   detail::requirePositive("camera.resolution_y", c.resolution_y),
                   detail::requirePositive("camera.focal_length", c.focal_length),
                   detail::requirePositive("camera.pixels_per_metre_x", c.pixels_per_metre_x),
                   detail::requirePositive("camera.pixels_per_metre_y", c.pixels_per_metre_y),
                   detail::requirePositive("altitude", altitude)})
    if (!s) return s.error();
  // Section III.A.1: l = z·r / (f·D).
  return CameraFootprint{altitude * c.resolution_x / (c.focal_length * c.pixels_per_metre_x),
                         altitude * c.resolution_y / (c.focal_length * c.pixels_per_metre_y)};
}

std::vector<Eigen::Vector3d> CoveragePlan::waypoints(double altitude) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(2 * lanes.size());
  for (const CoverageLane& lane : lanes) {
    out.emplace_back(lane.start.x(), lane.start.y(), altitude);
    out.emplace_back(lane.end.x(), lane.end.y(), altitude);
  }
  return out;
}

Result<CoveragePlan> rectangleCoverage(const RectangleArea& area, const CameraFootprint& fp,
                                       double overlap) {
  for (Status s : {detail::requireFinite("area.centre.x", area.centre.x()),
                   detail::requireFinite("area.centre.y", area.centre.y()),
                   detail::requirePositive("area.length_x", area.length_x),
                   detail::requirePositive("area.length_y", area.length_y),
                   detail::requirePositive("footprint.length_x", fp.length_x),
                   detail::requirePositive("footprint.length_y", fp.length_y),
                   detail::requireNonNegative("overlap", overlap)})
    if (!s) return s.error();
  if (overlap >= fp.length_x)
    return makeError("overlap: must be below the footprint length_x " +
                     detail::formatNumber(fp.length_x) + " m, got " + detail::formatNumber(overlap));

  const Eigen::Vector2d c = area.centre;
  const double Lx = area.length_x, Ly = area.length_y, lx = fp.length_x, ly = fp.length_y;
  const double spacing = lx - overlap;
  // Lanes k = 0..K−1: the smallest K whose last band reaches the far edge.
  const int lanes = Lx <= lx ? 1 : 1 + static_cast<int>(std::ceil((Lx - lx) / spacing - 1e-9));
  const double x_last = c.x() + Lx / 2 - lx / 2;
  const double y_low = Ly <= ly ? c.y() : c.y() - Ly / 2 + ly / 2;
  const double y_high = Ly <= ly ? c.y() : c.y() + Ly / 2 - ly / 2;

  CoveragePlan plan;
  plan.direction = M_PI / 2;
  plan.footprint_across = lx;
  plan.footprint_along = ly;
  for (int k = 0; k < lanes; ++k) {
    const int i = 2 * k;  // the paper's even index; i + 1 is the odd one
    // ξ_mi (i even) = p_c − ½(L_x, L_y) + ½(l_x(1+i), l_y) − ½(δ_r·i, 0)
    double x = c.x() - Lx / 2 + 0.5 * lx * (1 + i) - 0.5 * overlap * i;
    if (Lx <= lx) x = c.x();
    x = std::min(x, x_last < c.x() ? c.x() : x_last);
    plan.lanes.push_back({Eigen::Vector2d(x, y_low), Eigen::Vector2d(x, y_high)});
  }
  return plan;
}

}  // namespace airground::control
