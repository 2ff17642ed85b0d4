#include "airground/calib/pose_pairs_file.h"

#include <filesystem>

#include "airground/core/input_file.h"
#include "airground/core/yaml_reader.h"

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

PatternSpec readTarget(YamlMap target) {
  PatternSpec spec;
  const YamlNode pattern = target.get("pattern");
  const std::string name = pattern.string(64);
  auto kind = parsePatternKind(name);
  // The file's value, escaped (it may hold any byte), not the option's message.
  if (!kind) pattern.fail(quotedValue(name) + " is not one of chessboard, circles, charuco");
  spec.kind = *kind;
  spec.cols = static_cast<int>(target.integer("cols", 2, 1000));
  spec.rows = static_cast<int>(target.integer("rows", 2, 1000));
  spec.square_m = target.number("square", 1e-4, 10.0);
  spec.marker_m = target.number("marker", 1e-4, 10.0, spec.marker_m);
  spec.dictionary = target.string("dict", spec.dictionary, 256);
  target.finish();
  if (Status valid = validatePattern(spec); !valid) target.node().fail(valid.error().message);
  return spec;
}

PosePairsFile readPairs(YamlMap& top, const std::string& path) {
  checkFormat(top, kFormat, kVersion);
  const std::string base = std::filesystem::path(path).parent_path().string();
  PosePairsFile file;
  if (auto camera = top.optional("camera")) file.camera = resolved(base, camera->string());
  if (auto target = top.optionalMap("target")) file.target = readTarget(*target);
  const std::vector<YamlNode> pairs = top.get("pairs").list(0, kMaxPosePairs);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const YamlNode& node = pairs[i];
    if (!node.isMap()) node.fail("must be a map with ITB and CTO or image, got " + node.shown());
    YamlMap item(node);
    PosePairEntry entry;
    entry.name = item.string("name", "pair " + std::to_string(i), 256);
    entry.iTb = readPose(item.get("ITB"));
    if (item.has("CTO")) {
      entry.cTo = readPose(item.get("CTO"));
    } else if (item.has("image")) {
      const YamlNode image = item.get("image");
      entry.image = resolved(base, image.string());
      if (file.camera.empty() || !file.target) image.fail("needs the file's 'camera' and 'target' fields");
    } else {
      node.fail("needs field 'CTO' or field 'image'");
    }
    item.finish();
    file.pairs.push_back(entry);
  }
  top.finish();
  return file;
}

}  // namespace

Result<PosePairsFile> readPosePairsFile(const std::string& path) {
  return readYamlFile<PosePairsFile>(path, [&](YamlMap& top) { return readPairs(top, path); });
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
  return writeFileAtomically(path, std::string(out.c_str()) + "\n");
}

}  // namespace airground::calib
