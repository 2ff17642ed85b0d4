#pragma once
// A pose in this project's YAML files: a map with `matrix` (3 × 4 [R | t], row-major,
// 17 significant digits, authoritative) and, for people, `translation_m` and
// `quaternion_wxyz`; a hand-written map may give only the latter two.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"
#include "airground/core/yaml_reader.h"

namespace airground::calib {

/// Emits the pose as a map (the emitter must use 17-digit doubles).
void emitPose(YAML::Emitter& out, const vpHomogeneousMatrix& pose);

/// Largest translation a pose may hold, m: far beyond any calibration rig, small enough
/// that the hand-eye least squares stay well conditioned (1e300 m made GSL's SVD abort).
inline constexpr double kMaxTranslationM = 1000.0;

/// Reads a pose map (inside readYaml: throws YamlFailure naming the file, line and field,
/// e.g. "pairs.yaml:7: field 'pairs[0].CTO.translation_m' ..."). Every number finite, the
/// translation within ±kMaxTranslationM, the rotation a rotation (unit quaternion).
vpHomogeneousMatrix readPose(const YamlNode& node);

/// Refuses a file whose `format` and `version` are not this project's (inside readYaml).
void checkFormat(YamlMap& top, const char* format, int version);

}  // namespace airground::calib
