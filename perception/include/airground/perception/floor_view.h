#pragma once
// The marker sides a camera of known pose can see on the floor: the paper's a = f·d/z
// (section III-A-2) generalised to a tilted camera. A marker of side d lying on the floor
// at depth Z along the optical axis has an image side of about f·d/Z; over the image, Z runs
// between the depths of the nearest and the farthest floor points in view, so the sides
// run between f·d/Z_max and f·d/Z_min. Looking straight down from height h, Z = h
// everywhere and the range is the paper's single a = f·d/h.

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

/// The image sides (px) of a marker of side marker_side_m lying on the floor anywhere in
/// the image: [f·d/Z_max, f·d/Z_min] over the floor seen in the image (sampled on a 9×9
/// grid, which bounds a depth that varies monotonically along each image line), with
/// f = (px + py)/2; empty when no pixel sees the floor.
std::optional<MarkerSideRange> floorSideRange(const vpCameraParameters& cam, const vpHomogeneousMatrix& iTc,
                                              double marker_side_m, cv::Size image, double floor_z = 0.0);

}  // namespace airground::perception
