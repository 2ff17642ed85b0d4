#pragma once
// What the renderer knows exactly about a frame: the camera pose and, for every marker in
// view, its id, corners, pose and the perturbations that apply to it. This is also what a
// dataset stores per frame.

#include <array>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImagePoint.h>

namespace airground::render {

/// Names of the perturbations a marker can carry (breakdown keys of `dataset eval`).
namespace perturbation {
inline constexpr const char* kStrokes = "strokes";        ///< dark strokes across its margin
inline constexpr const char* kOcclusion = "occlusion";    ///< partly hidden by an obstacle
inline constexpr const char* kShadow = "shadow";          ///< under a soft shadow
inline constexpr const char* kTruncated = "truncated";    ///< partly outside the image
inline constexpr const char* kMotionBlur = "motion_blur"; ///< camera moved ≥ 0.5 px in exposure
}  // namespace perturbation

struct MarkerTruth {
  int id = -1;
  std::string dictionary;
  double side_m = 0.0;
  /// Projections of the exact 3D corners through the camera model (distortion included),
  /// OpenCV order TL, TR, BR, BL in M. vpImagePoint stores (i, j) = (v, u).
  std::array<vpImagePoint, 4> corners;
  vpHomogeneousMatrix cTm;     ///< pose of the marker in the camera frame
  vpHomogeneousMatrix iTm;     ///< pose of the marker in the inertial frame
  bool fully_visible = false;  ///< all corners inside the image and nothing occludes it
  double occluded_fraction = 0.0;  ///< fraction of its black square hidden by obstacles
  std::vector<std::string> perturbations;  ///< names from airground::render::perturbation

  bool has(const std::string& name) const;
};

/// The optics applied to a frame, recorded with it.
struct FrameConditions {
  double blur_sigma_px = 0.0;
  double noise_sigma = 0.0;
  double motion_blur_px = 0.0;  ///< longest image displacement during the exposure
  /// Longest image displacement of floor points during the rows' readout (the shear; not
  /// in the dataset format: no preset has a rolling shutter).
  double rolling_shutter_px = 0.0;
  double illumination_gradient = 0.0;
};

struct FrameTruth {
  vpHomogeneousMatrix iTc;  ///< camera pose at mid-exposure
  FrameConditions conditions;
  std::vector<MarkerTruth> markers;  ///< markers in view (at least one corner in the image)
};

}  // namespace airground::render
