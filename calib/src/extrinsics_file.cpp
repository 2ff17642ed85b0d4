#include "airground/calib/extrinsics_file.h"


#include "airground/core/input_file.h"
#include "airground/core/yaml_reader.h"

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
  return writeFileAtomically(path, std::string(out.c_str()) + "\n");
}

namespace {

CameraExtrinsics readExtrinsics(YamlMap& top) {
  checkFormat(top, kFormat, kVersion);
  CameraExtrinsics extrinsics;
  extrinsics.parent_frame = top.string("parent_frame", extrinsics.parent_frame, 256);
  extrinsics.child_frame = top.string("child_frame", extrinsics.child_frame, 256);
  extrinsics.bTc = readPose(top.get("BTC"));
  if (auto c = top.optionalMap("calibration")) {
    ExtrinsicsProvenance p;
    p.method = c->string("method", p.method, 256);
    p.pairs = static_cast<int>(c->integer("pairs", 0, 1000000, p.pairs));
    p.rms_translation_m = c->number("rms_translation_m", 0.0, 1e6, p.rms_translation_m);
    p.rms_rotation_deg = c->number("rms_rotation_deg", 0.0, 360.0, p.rms_rotation_deg);
    c->finish();
    extrinsics.provenance = p;
  }
  top.finish();
  return extrinsics;
}

}  // namespace

Result<CameraExtrinsics> readExtrinsicsFile(const std::string& path) {
  return readYamlFile<CameraExtrinsics>(path, readExtrinsics);
}

}  // namespace airground::calib
