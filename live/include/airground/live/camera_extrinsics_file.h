#pragma once
// BTC, the pose of the camera in the body frame, read from an extrinsics YAML. Until the
// calibration library's file lands this reads its own small format, version 1:
//
//   format: airground-extrinsics
//   version: 1
//   bTc:
//     translation: [x, y, z]        # metres, the camera's origin in B
//     quaternion: [qw, qx, qy, qz]  # Hamilton, scalar first, rotation of C in B

#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"

namespace airground::live {

/// Reads BTC; errors name the file and the field.
Result<vpHomogeneousMatrix> readCameraExtrinsics(const std::string& path);

}  // namespace airground::live
