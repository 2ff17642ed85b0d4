#pragma once
// The marker sides a camera of known pose can see on the floor: the paper's a = f·d/z
// (section III-A-2) generalised to a tilted camera. Looking straight down from height h,
// every floor point is at depth h and the range is the paper's single a = f·d/h. A tilted
// camera sees the floor at depths from Z_min to Z_max, and foreshortened: a marker lying on
// the floor at depth Z has its side along the view's slope shorter than f·d/Z, and by how
// much the projection's Jacobian at that floor point tells.

#include <optional>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/perception/candidate_detector.h"

namespace airground::perception {

/// Depth along the optical axis (m) of the floor point (z = floor_z in I) seen at pixel
/// (u, v) by a camera at pose iTc; empty when that pixel's ray does not meet the floor in
/// front of the camera (it looks above the horizon, or the camera is under the floor).
std::optional<double> floorDepthAt(const vpCameraParameters& cam, const vpHomogeneousMatrix& iTc, double u,
                                   double v, double floor_z = 0.0);

/// The mean image side (px, a quarter of the perimeter) of a marker of side marker_side_m
/// lying on the floor, at any place in the image and any turn: over the floor points seen
/// on a 9×9 pixel grid, from d(σ1 + σ2)/2 to d·√((σ1² + σ2²)/2), σ1 and σ2 the singular
/// values of the Jacobian from floor displacements (m) to pixels there. Straight down, both
/// are f/Z (f = px = py). Empty when no pixel sees the floor. The depths alone,
/// [f·d/Z_max, f·d/Z_min], left out the foreshortened markers of a tilted view.
std::optional<MarkerSideRange> floorSideRange(const vpCameraParameters& cam, const vpHomogeneousMatrix& iTc,
                                              double marker_side_m, cv::Size image, double floor_z = 0.0);

}  // namespace airground::perception
