#include "yaml_pose.h"

#include <cmath>

#include <visp3/core/vpQuaternionVector.h>

namespace airground::calib {

void emitPose(YAML::Emitter& out, const vpHomogeneousMatrix& T) {
  const vpQuaternionVector q(T.getRotationMatrix());  // ViSP stores (x, y, z, w)
  out << YAML::BeginMap;
  out << YAML::Key << "matrix" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 4; ++c) out << T[r][c];
  }
  out << YAML::EndSeq;
  out << YAML::Key << "translation_m" << YAML::Value << YAML::Flow << YAML::BeginSeq << T[0][3] << T[1][3]
      << T[2][3] << YAML::EndSeq;
  out << YAML::Key << "quaternion_wxyz" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.w() << q.x()
      << q.y() << q.z() << YAML::EndSeq;
  out << YAML::EndMap;
}

Result<std::vector<double>> readNumbers(const YAML::Node& node, size_t n, const std::string& where,
                                        const std::string& field) {
  if (!node || !node.IsSequence() || node.size() != n) {
    return makeError(where + ": field '" + field + "' must be a list of " + std::to_string(n) + " numbers");
  }
  std::vector<double> values;
  for (const YAML::Node& item : node) {
    try {
      values.push_back(item.as<double>());
    } catch (const YAML::Exception&) {
      return makeError(where + ": field '" + field + "' holds '" + item.Scalar() + "', not a number");
    }
  }
  return values;
}

Result<vpHomogeneousMatrix> readPose(const YAML::Node& node, const std::string& where,
                                     const std::string& field) {
  if (!node || !node.IsMap()) {
    return makeError(where + ": field '" + field + "' must be a pose (matrix, or translation_m and quaternion_wxyz)");
  }
  vpHomogeneousMatrix T;
  if (node["matrix"]) {
    auto m = readNumbers(node["matrix"], 12, where, field + ".matrix");
    if (!m) return m.error();
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 4; ++c) T[r][c] = (*m)[r * 4 + c];
    }
    if (!T.getRotationMatrix().isARotationMatrix(1e-6)) {
      return makeError(where + ": field '" + field + ".matrix' does not hold a rotation");
    }
    return T;
  }
  auto t = readNumbers(node["translation_m"], 3, where, field + ".translation_m");
  if (!t) return t.error();
  auto q = readNumbers(node["quaternion_wxyz"], 4, where, field + ".quaternion_wxyz");
  if (!q) return q.error();
  const std::vector<double>& w = *q;
  const double norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  if (std::abs(norm - 1.0) > 1e-6) {
    return makeError(where + ": field '" + field + ".quaternion_wxyz' is not a unit quaternion (norm " +
                     std::to_string(norm) + ")");
  }
  T.buildFrom(vpTranslationVector((*t)[0], (*t)[1], (*t)[2]),
              vpRotationMatrix(vpQuaternionVector(w[1], w[2], w[3], w[0])));
  return T;
}

}  // namespace airground::calib
