#include "airground/live/camera_extrinsics_file.h"

#include <cmath>
#include <vector>

#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpTranslationVector.h>
#include <yaml-cpp/yaml.h>

namespace airground::live {

namespace {

Result<std::vector<double>> numbers(const YAML::Node& node, std::size_t n, const std::string& where) {
  if (!node || !node.IsSequence() || node.size() != n)
    return makeError(where + ": expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> v;
  for (const auto& x : node) {
    try {
      v.push_back(x.as<double>());
    } catch (const YAML::Exception&) {
      return makeError(where + ": '" + x.Scalar() + "' is not a number");
    }
  }
  return v;
}

}  // namespace

Result<vpHomogeneousMatrix> readCameraExtrinsics(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return makeError("extrinsics '" + path + "': cannot open");
  } catch (const YAML::Exception& e) {
    return makeError("extrinsics '" + path + "':" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const YAML::Node b = root["bTc"];
  if (!b || !b.IsMap()) return makeError("extrinsics '" + path + "': field 'bTc' missing");
  auto t = numbers(b["translation"], 3, path + ": field 'bTc.translation'");
  if (!t) return t.error();
  auto q = numbers(b["quaternion"], 4, path + ": field 'bTc.quaternion'");
  if (!q) return q.error();
  const double norm = std::sqrt((*q)[0] * (*q)[0] + (*q)[1] * (*q)[1] + (*q)[2] * (*q)[2] + (*q)[3] * (*q)[3]);
  if (std::abs(norm - 1.0) > 1e-3) return makeError(path + ": field 'bTc.quaternion' is not a unit quaternion");
  vpHomogeneousMatrix bTc;
  // vpQuaternionVector stores (x, y, z, w).
  bTc.buildFrom(vpTranslationVector((*t)[0], (*t)[1], (*t)[2]),
                vpQuaternionVector((*q)[1] / norm, (*q)[2] / norm, (*q)[3] / norm, (*q)[0] / norm));
  return bTc;
}

}  // namespace airground::live
