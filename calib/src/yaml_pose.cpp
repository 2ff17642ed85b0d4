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

void checkFormat(YamlMap& top, const char* format, int version) {
  const YamlNode f = top.get("format");
  if (f.string(64) != format) f.fail("must be '" + std::string(format) + "', got " + f.shown());
  const YamlNode v = top.get("version");
  if (v.integer() != version) v.fail("must be " + std::to_string(version) + ", got " + v.shown());
}

vpHomogeneousMatrix readPose(const YamlNode& node) {
  if (!node.isMap()) node.fail("must be a pose (matrix, or translation_m and quaternion_wxyz), got " + node.shown());
  YamlMap pose(node);
  vpHomogeneousMatrix T;
  if (pose.has("matrix")) {
    const YamlNode matrix = pose.get("matrix");
    const std::vector<double> m = matrix.numbers(12, -kMaxTranslationM, kMaxTranslationM);
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 4; ++c) T[r][c] = m[r * 4 + c];
    }
    if (!T.getRotationMatrix().isARotationMatrix(1e-6)) matrix.fail("does not hold a rotation");
    // The people's fields repeat the matrix, which is authoritative; they must still be numbers.
    if (auto t = pose.optional("translation_m")) (void)t->numbers(3, -kMaxTranslationM, kMaxTranslationM);
    if (auto q = pose.optional("quaternion_wxyz")) (void)q->numbers(4, -2.0, 2.0);
    pose.finish();
    return T;
  }
  const std::vector<double> t = pose.get("translation_m").numbers(3, -kMaxTranslationM, kMaxTranslationM);
  const YamlNode quaternion = pose.get("quaternion_wxyz");
  const std::vector<double> w = quaternion.numbers(4, -2.0, 2.0);
  const double norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  if (!(std::abs(norm - 1.0) <= 1e-6)) quaternion.fail("is not a unit quaternion (norm " + std::to_string(norm) + ")");
  pose.finish();
  T.buildFrom(vpTranslationVector(t[0], t[1], t[2]), vpRotationMatrix(vpQuaternionVector(w[1], w[2], w[3], w[0])));
  return T;
}

}  // namespace airground::calib
