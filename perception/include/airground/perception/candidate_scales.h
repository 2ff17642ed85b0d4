#pragma once
// The scales of the size-aware candidate pipeline (candidate_detector.h): the expected
// marker side a = f·d/z (paper, section III.A.3), the sides a_k searched when only a range
// is known, and what each stage needs at one scale (windows, disks, tolerances in pixels).
// The octaves a wide range is cut into, each searched on a reduced image, are the robust
// detector's (searchOctaves in robust_marker_detector.h).

#include <vector>

#include <opencv2/core.hpp>

#include "airground/perception/candidate_params.h"
#include "airground/perception/quad_fit.h"

namespace airground::perception {

/// Expected side of a marker in the image, in pixels: a = f·d/z (paper, section III.A.3),
/// for a camera looking straight down at the ground plane.
/// @param focal_px      focal length f in pixels
/// @param marker_side_m side d of the marker's black square, in metres
/// @param altitude_m    distance z from the camera to the ground, in metres (> 0)
double expectedMarkerSidePx(double focal_px, double marker_side_m, double altitude_m);

/// The sides a_k at which the pipeline runs for a range (one scale when the range is a
/// single value), geometric with ratio (1+s)/(1-s) so the windows [a_k(1-s), a_k(1+s)]
/// tile the range.
std::vector<double> candidateScales(const MarkerSideRange& range, double spacing);

/// What the pipeline needs at one scale a, in pixels.
struct ScaleSettings {
  double a = 0.0;
  QuadSideWindow window;          ///< stage 6's sides, [a(1-t) - slack, a(1+t) + slack]
  double min_area_px = 0.0;       ///< stage 3: min_area_fraction of the shortest side²
  int closing_px = 1;             ///< stage 4: closing disk (odd), ≤ 1 for none
  cv::Mat opening;                ///< stage 4: opening disk, empty for none
  double max_hole_extent_px = 0.0;  ///< stage 4: holes filled up to this extent (0: none)
  double min_hole_wall_px = 0.0;    ///< stage 4: and walled off by at least this
  double epsilon_px = 0.0, max_epsilon_px = 0.0, inlier_px = 0.0;  ///< stage 5
  double max_outline_px = 0.0;  ///< stage 5: longer outlines are not fitted (max_outline_perimeters)
};

/// The settings of every scale of params.side_px (candidateScales), in increasing a, that
/// a marker can have in an image whose diagonal is max_side_px: a side given for another
/// camera, or an altitude of a few millimetres, would otherwise build disks and windows
/// larger than the image. Empty when no scale fits.
std::vector<ScaleSettings> scaleSettings(const RobustCandidateParams& params, double max_side_px);

/// Stage 1's window for markers of side side_px: threshold_window_modules of their module
/// (side_px/b), the odd number of pixels nearest, at least 3. The pipeline gives it the
/// geometric middle of the scales it searches.
int thresholdWindowPx(const RobustCandidateParams& params, double side_px);

}  // namespace airground::perception
