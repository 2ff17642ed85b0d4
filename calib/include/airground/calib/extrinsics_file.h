#pragma once
// The camera-to-body extrinsics file (YAML, format "airground-extrinsics", version 1; see
// docs/calibration.md) that `airground calib extrinsics` writes and the perception pipeline
// and the mission read. The 3 × 4 matrix [R | t] of BTC is stored with 17 significant
// digits, so a file read back gives the very same doubles; translation and quaternion are
// written alongside for people and accepted as the pose when no matrix is given.
// Poses in the pose-pairs file use the same map (matrix | translation_m + quaternion_wxyz).

#include <optional>
#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"

namespace airground::calib {

/// How the extrinsics were estimated (written for the record; optional on reading).
struct ExtrinsicsProvenance {
  std::string method;          ///< e.g. "visp-hand-eye"
  int pairs = 0;
  double rms_translation_m = 0.0;
  double rms_rotation_deg = 0.0;
};

struct CameraExtrinsics {
  std::string parent_frame = "B";  ///< the body
  std::string child_frame = "C";   ///< the camera
  vpHomogeneousMatrix bTc;         ///< pose of the camera in the body frame
  std::optional<ExtrinsicsProvenance> provenance;
};

Status writeExtrinsicsFile(const std::string& path, const CameraExtrinsics& extrinsics);

/// Errors name the file and the field: missing file, not YAML, wrong format or version,
/// a matrix that is not 12 numbers or not a rotation, a quaternion that is not unit.
Result<CameraExtrinsics> readExtrinsicsFile(const std::string& path);

}  // namespace airground::calib
