#pragma once
// A pose in this project's YAML files: a map with `matrix` (3 × 4 [R | t], row-major,
// 17 significant digits, authoritative) and, for people, `translation_m` and
// `quaternion_wxyz`; a hand-written map may give only the latter two.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"

namespace airground::calib {

/// Emits the pose as a map (the emitter must use 17-digit doubles).
void emitPose(YAML::Emitter& out, const vpHomogeneousMatrix& pose);

/// Reads a pose map; errors are "<where>: field '<field>.<key>' ...".
Result<vpHomogeneousMatrix> readPose(const YAML::Node& node, const std::string& where,
                                     const std::string& field);

/// A list of n numbers, or an error naming where and field.
Result<std::vector<double>> readNumbers(const YAML::Node& node, size_t n, const std::string& where,
                                        const std::string& field);

}  // namespace airground::calib
