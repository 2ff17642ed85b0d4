#include "airground/perception/candidate_scales.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "airground/perception/component_mask.h"

namespace airground::perception {

double expectedMarkerSidePx(double focal_px, double marker_side_m, double altitude_m) {
  return focal_px * marker_side_m / altitude_m;  // paper, section III.A.3: a = f·d/z
}

std::vector<double> candidateScales(const MarkerSideRange& range, double spacing) {
  if (range.max_px <= range.min_px) return {range.min_px};
  const double t = spacing;
  std::vector<double> scales;
  // First window starts at min_px; each next one starts where the previous ended.
  for (double a = range.min_px / (1.0 - t);; a *= (1.0 + t) / (1.0 - t)) {
    scales.push_back(a);
    if (a * (1.0 + t) >= range.max_px) break;
  }
  return scales;
}

std::vector<ScaleSettings> scaleSettings(const RobustCandidateParams& params, double max_side_px) {
  std::vector<ScaleSettings> settings;
  const double t = params.side_tolerance;
  const int b = params.marker_bits;
  for (const double a : candidateScales(params.side_px, params.scale_spacing)) {
    const double module = a / b;
    ScaleSettings s;
    s.a = a;
    s.window = {a * (1.0 - t) - params.side_slack_px, a * (1.0 + t) + params.side_slack_px,
                params.min_side_ratio};
    if (s.window.min_side_px > max_side_px) break;  // the scales increase
    s.min_area_px = params.min_area_fraction * s.window.min_side_px * s.window.min_side_px;
    s.closing_px = oddKernelSize(params.closing_diameter_modules * module);
    const int opening_px = oddKernelSize(params.opening_diameter_modules * module);
    if (opening_px > 1) s.opening = diskElement(opening_px);
    // The code area spans (b-2) modules, √2 times that across a diagonal.
    if (params.fill_holes) {
      s.max_hole_extent_px = ((b - 2) * std::sqrt(2.0) + params.fill_hole_slack_modules) * module;
      s.min_hole_wall_px = params.min_hole_wall_modules * module;
    }
    s.epsilon_px = params.polygon_epsilon_fraction * a;
    s.max_epsilon_px = params.polygon_epsilon_max_fraction * a;
    s.inlier_px = params.quad_fit_inlier_modules * module;
    s.max_outline_px = params.max_outline_perimeters * 4.0 * s.window.max_side_px;
    settings.push_back(std::move(s));
  }
  return settings;
}

int thresholdWindowPx(const RobustCandidateParams& params, double side_px) {
  const double module = side_px / params.marker_bits;
  return std::max(3, oddKernelSize(params.threshold_window_modules * module));
}

}  // namespace airground::perception
