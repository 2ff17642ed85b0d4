#include "airground/calib/extrinsics_file.h"

#include <fstream>

#include <yaml-cpp/yaml.h>

#include "yaml_pose.h"

namespace airground::calib {

namespace {
constexpr const char* kFormat = "airground-extrinsics";
constexpr int kVersion = 1;
}  // namespace

Status writeExtrinsicsFile(const std::string& path, const CameraExtrinsics& extrinsics) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment("Camera-to-body extrinsics: pose BTC of the camera frame C in the body frame B (docs/calibration.md)");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "version" << YAML::Value << kVersion;
  out << YAML::Key << "parent_frame" << YAML::Value << extrinsics.parent_frame;
  out << YAML::Key << "child_frame" << YAML::Value << extrinsics.child_frame;
  out << YAML::Key << "BTC" << YAML::Value;
  emitPose(out, extrinsics.bTc);
  if (extrinsics.provenance) {
    const ExtrinsicsProvenance& p = *extrinsics.provenance;
    out << YAML::Key << "calibration" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "method" << YAML::Value << p.method;
    out << YAML::Key << "pairs" << YAML::Value << p.pairs;
    out << YAML::Key << "rms_translation_m" << YAML::Value << p.rms_translation_m;
    out << YAML::Key << "rms_rotation_deg" << YAML::Value << p.rms_rotation_deg;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  std::ofstream file(path);
  if (!file) return makeError(path + ": cannot open for writing");
  file << out.c_str() << "\n";
  if (!file) return makeError(path + ": write failed");
  return okStatus();
}

Result<CameraExtrinsics> readExtrinsicsFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return makeError(path + ": cannot open extrinsics file");
  } catch (const YAML::Exception& e) {
    return makeError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) return makeError(path + ": not an extrinsics file (expected a YAML map)");
  if (!root["format"] || root["format"].Scalar() != kFormat) {
    return makeError(path + ": field 'format' must be '" + std::string(kFormat) + "'");
  }
  if (!root["version"] || root["version"].Scalar() != std::to_string(kVersion)) {
    return makeError(path + ": field 'version' must be " + std::to_string(kVersion));
  }
  CameraExtrinsics extrinsics;
  if (root["parent_frame"]) extrinsics.parent_frame = root["parent_frame"].Scalar();
  if (root["child_frame"]) extrinsics.child_frame = root["child_frame"].Scalar();
  auto bTc = readPose(root["BTC"], path, "BTC");
  if (!bTc) return bTc.error();
  extrinsics.bTc = *bTc;
  if (const YAML::Node c = root["calibration"]; c && c.IsMap()) {
    ExtrinsicsProvenance p;
    try {
      if (c["method"]) p.method = c["method"].Scalar();
      if (c["pairs"]) p.pairs = c["pairs"].as<int>();
      if (c["rms_translation_m"]) p.rms_translation_m = c["rms_translation_m"].as<double>();
      if (c["rms_rotation_deg"]) p.rms_rotation_deg = c["rms_rotation_deg"].as<double>();
    } catch (const YAML::Exception&) {
      return makeError(path + ": field 'calibration' holds a value of the wrong type");
    }
    extrinsics.provenance = p;
  }
  return extrinsics;
}

}  // namespace airground::calib
