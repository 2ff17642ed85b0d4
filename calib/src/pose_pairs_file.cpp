#include "airground/calib/pose_pairs_file.h"

#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "yaml_pose.h"

namespace airground::calib {

namespace {

constexpr const char* kFormat = "airground-pose-pairs";
constexpr int kVersion = 1;

std::string resolved(const std::string& base_dir, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

Result<PatternSpec> readTarget(const YAML::Node& node, const std::string& path) {
  PatternSpec spec;
  try {
    if (!node["pattern"]) return makeError(path + ": field 'target.pattern' is missing");
    auto kind = parsePatternKind(node["pattern"].Scalar());
    if (!kind) return makeError(path + ": field 'target.pattern': " + kind.error().message);
    spec.kind = *kind;
    if (!node["cols"] || !node["rows"] || !node["square"]) {
      return makeError(path + ": field 'target' needs cols, rows and square");
    }
    spec.cols = node["cols"].as<int>();
    spec.rows = node["rows"].as<int>();
    spec.square_m = node["square"].as<double>();
    if (node["marker"]) spec.marker_m = node["marker"].as<double>();
    if (node["dict"]) spec.dictionary = node["dict"].Scalar();
  } catch (const YAML::Exception&) {
    return makeError(path + ": field 'target' holds a value of the wrong type");
  }
  if (Status valid = validatePattern(spec); !valid) return makeError(path + ": target: " + valid.error().message);
  return spec;
}

}  // namespace

Result<PosePairsFile> readPosePairsFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return makeError(path + ": cannot open pose-pairs file");
  } catch (const YAML::Exception& e) {
    return makeError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["format"] || root["format"].Scalar() != kFormat) {
    return makeError(path + ": field 'format' must be '" + std::string(kFormat) + "'");
  }
  if (!root["version"] || root["version"].Scalar() != std::to_string(kVersion)) {
    return makeError(path + ": field 'version' must be " + std::to_string(kVersion));
  }
  const std::string base = std::filesystem::path(path).parent_path().string();
  PosePairsFile file;
  if (root["camera"]) file.camera = resolved(base, root["camera"].Scalar());
  if (root["target"]) {
    auto target = readTarget(root["target"], path);
    if (!target) return target.error();
    file.target = *target;
  }
  const YAML::Node pairs = root["pairs"];
  if (!pairs || !pairs.IsSequence()) return makeError(path + ": field 'pairs' must be a list");
  for (size_t i = 0; i < pairs.size(); ++i) {
    const std::string where = path + ": pairs[" + std::to_string(i) + "]";
    const YAML::Node item = pairs[i];
    if (!item.IsMap()) return makeError(where + ": must be a map with ITB and CTO or image");
    PosePairEntry entry;
    entry.name = item["name"] ? item["name"].Scalar() : "pair " + std::to_string(i);
    auto iTb = readPose(item["ITB"], where, "ITB");
    if (!iTb) return iTb.error();
    entry.iTb = *iTb;
    if (item["CTO"]) {
      auto cTo = readPose(item["CTO"], where, "CTO");
      if (!cTo) return cTo.error();
      entry.cTo = *cTo;
    } else if (item["image"]) {
      entry.image = resolved(base, item["image"].Scalar());
      if (file.camera.empty() || !file.target) {
        return makeError(where + ": an image pair needs the file's 'camera' and 'target' fields");
      }
    } else {
      return makeError(where + ": needs field 'CTO' or field 'image'");
    }
    file.pairs.push_back(entry);
  }
  return file;
}

Status writePosePairsFile(const std::string& path, const PosePairsFile& file) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "version" << YAML::Value << kVersion;
  if (!file.camera.empty()) out << YAML::Key << "camera" << YAML::Value << file.camera;
  if (file.target) {
    const PatternSpec& t = *file.target;
    out << YAML::Key << "target" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "pattern" << YAML::Value << patternKindName(t.kind);
    out << YAML::Key << "cols" << YAML::Value << t.cols;
    out << YAML::Key << "rows" << YAML::Value << t.rows;
    out << YAML::Key << "square" << YAML::Value << t.square_m;
    if (t.kind == PatternKind::charuco) {
      out << YAML::Key << "marker" << YAML::Value << t.marker_m;
      out << YAML::Key << "dict" << YAML::Value << t.dictionary;
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "pairs" << YAML::Value << YAML::BeginSeq;
  for (const PosePairEntry& pair : file.pairs) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << pair.name;
    out << YAML::Key << "ITB" << YAML::Value;
    emitPose(out, pair.iTb);
    if (pair.cTo) {
      out << YAML::Key << "CTO" << YAML::Value;
      emitPose(out, *pair.cTo);
    } else {
      out << YAML::Key << "image" << YAML::Value << pair.image;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  std::ofstream stream(path);
  if (!stream) return makeError(path + ": cannot open for writing");
  stream << out.c_str() << "\n";
  return stream ? okStatus() : Status(makeError(path + ": write failed"));
}

}  // namespace airground::calib
