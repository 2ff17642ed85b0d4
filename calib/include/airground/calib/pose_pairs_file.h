#pragma once
// The input of `airground calib extrinsics`: pairs of a body pose ITB (motion capture) and
// either the pose CTO of the calibration target or an image of it (then the tool estimates
// CTO with the camera's intrinsics). YAML, format "airground-pose-pairs", version 1; see
// docs/calibration.md. Relative paths are relative to the pairs file's folder.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/calib/calibration_pattern.h"
#include "airground/calib/hand_eye_calibration.h"
#include "airground/core/result.h"

namespace airground::calib {

/// Most pairs a file may hold (docs/calibration.md): those calibrated at once.
inline constexpr std::size_t kMaxPosePairs = kMaxHandEyePairs;

struct PosePairEntry {
  std::string name;                        ///< given, or "pair N"
  vpHomogeneousMatrix iTb;
  std::optional<vpHomogeneousMatrix> cTo;  ///< given, or
  std::string image;                       ///< an image of the target (resolved path)
};

struct PosePairsFile {
  std::string camera;                 ///< camera file (resolved path); needed with images
  std::optional<PatternSpec> target;  ///< needed with images
  std::vector<PosePairEntry> pairs;
};

/// Errors name the file, the line and the field ("pairs.yaml:12: field 'pairs[3].ITB' ...").
Result<PosePairsFile> readPosePairsFile(const std::string& path);

/// Writes the file; paths are written as given.
Status writePosePairsFile(const std::string& path, const PosePairsFile& file);

}  // namespace airground::calib
