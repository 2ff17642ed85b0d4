#include "airground/datasets/dataset_format.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpXmlParserCamera.h>
#include <yaml-cpp/yaml.h>

#include "airground/perception/apriltag_detector.h"
#include "airground/perception/marker_dictionary.h"
#include "airground/datasets/dataset_loader.h"
#include "airground/datasets/truth_json.h"

namespace airground::datasets {
namespace fs = std::filesystem;

namespace {

std::string imageName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.png", index);
  return std::string(kImagesFolder) + "/" + name;
}

/// Full-precision text of a double for YAML (the shortest form that reads back exactly).
std::string exact(double v) { return nlohmann::json(v).dump(); }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::string aprilTagFamilyOf(const std::string& dictionary) {
  const std::string prefix = "apriltag_";
  if (lower(dictionary).rfind(prefix, 0) == 0) return dictionary.substr(prefix.size());
  return dictionary;
}

bool isKnownDictionary(const std::string& name) {
  return perception::loadDictionary(name).ok() ||
         perception::aprilTagFamily(aprilTagFamilyOf(name)).ok();
}

Status writeDatasetYaml(const std::string& path, const DatasetInfo& info, std::size_t frames) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "airground-dataset";
  out << YAML::Key << "version" << YAML::Value << kDatasetFormatVersion;
  if (info.camera) {
    const vpCameraParameters& c = info.camera->intrinsics;
    const bool distorted = c.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion;
    out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "width" << YAML::Value << info.camera->width;
    out << YAML::Key << "height" << YAML::Value << info.camera->height;
    out << YAML::Key << "model" << YAML::Value << (distorted ? "visp_kud" : "pinhole");
    out << YAML::Key << "px" << YAML::Value << exact(c.get_px());
    out << YAML::Key << "py" << YAML::Value << exact(c.get_py());
    out << YAML::Key << "u0" << YAML::Value << exact(c.get_u0());
    out << YAML::Key << "v0" << YAML::Value << exact(c.get_v0());
    if (distorted) {
      out << YAML::Key << "kud" << YAML::Value << exact(c.get_kud());
      out << YAML::Key << "kdu" << YAML::Value << exact(c.get_kdu());
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "markers" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "dictionary" << YAML::Value << info.dictionary;
  out << YAML::Key << "side_m" << YAML::Value << exact(info.marker_side_m);
  out << YAML::EndMap;
  out << YAML::Key << "made_by" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : info.made_by) out << YAML::Key << k << YAML::Value << v;
  out << YAML::EndMap;
  out << YAML::Key << "frames" << YAML::Value << frames;
  out << YAML::Key << "images" << YAML::Value << kImagesFolder;
  out << YAML::Key << "ground_truth" << YAML::Value << (info.has_ground_truth ? kGroundTruthFile : "none");
  out << YAML::EndMap;
  std::ofstream f(path);
  f << "# airground dataset (docs/datasets.md)\n" << out.c_str() << "\n";
  if (!f) return makeError(path + ": cannot write");
  return okStatus();
}

DatasetWriter::DatasetWriter(std::string dir, DatasetInfo info)
    : dir_(std::move(dir)), info_(std::move(info)) {}

Result<DatasetWriter> DatasetWriter::create(const std::string& dir, const DatasetInfo& info) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / kDatasetYaml))
    return makeError(dir + ": holds a dataset already (remove it or choose another --out)");
  fs::create_directories(fs::path(dir) / kImagesFolder, ec);
  if (ec) return makeError(dir + ": cannot create (" + ec.message() + ")");
  DatasetWriter w(dir, info);
  if (!perception::predefinedDictionary(info.dictionary).ok() && fs::is_regular_file(info.dictionary, ec)) {
    const fs::path copy = fs::path(dir) / fs::path(info.dictionary).filename();
    if (!fs::equivalent(info.dictionary, copy, ec)) {
      fs::copy_file(info.dictionary, copy, fs::copy_options::overwrite_existing, ec);
      if (ec) return makeError(copy.string() + ": cannot copy the dictionary (" + ec.message() + ")");
    }
    w.dictionary_given_ = info.dictionary;
    w.info_.dictionary = copy.filename().string();
  }
  const DatasetInfo& recorded = w.info_;
  auto yaml = writeDatasetYaml((fs::path(dir) / kDatasetYaml).string(), recorded, 0);
  if (!yaml) return yaml.error();
  if (recorded.camera) {
    vpXmlParserCamera xml;
    const std::string path = (fs::path(dir) / "camera.xml").string();
    fs::remove(path, ec);  // vpXmlParserCamera will not save a camera name the file holds
    if (xml.save(recorded.camera->intrinsics, path, "camera", recorded.camera->width,
                 recorded.camera->height) != vpXmlParserCamera::SEQUENCE_OK)
      return makeError(path + ": cannot write");
  }
  w.truth_ = std::make_unique<std::ofstream>(fs::path(dir) / kGroundTruthFile);
  if (!*w.truth_) return makeError(dir + "/" + kGroundTruthFile + ": cannot write");
  return w;
}

Status DatasetWriter::add(const vpImage<unsigned char>& image, const FrameTruth& truth) {
  const std::string name = imageName(frames_);
  cv::Mat m;
  vpImageConvert::convert(image, m);
  const std::string path = (fs::path(dir_) / name).string();
  try {
    if (!cv::imwrite(path, m)) return makeError(path + ": cannot write");
  } catch (const cv::Exception& e) {
    return makeError(path + ": cannot write (" + e.what() + ")");
  }
  nlohmann::json j;
  if (dictionary_given_.empty()) {
    j = toJson(truth);
  } else {  // the markers of the custom dictionary name its copy
    FrameTruth recorded = truth;
    for (MarkerTruth& m : recorded.markers)
      if (m.dictionary == dictionary_given_) m.dictionary = info_.dictionary;
    j = toJson(recorded);
  }
  j["frame"] = frames_;
  j["image"] = name;
  *truth_ << j.dump() << '\n';
  truth_->flush();
  if (!*truth_) return makeError(dir_ + "/" + kGroundTruthFile + ": cannot write");
  ++frames_;
  return okStatus();
}

Status DatasetWriter::finish() {
  truth_->close();
  return writeDatasetYaml((fs::path(dir_) / kDatasetYaml).string(), info_, frames_);
}

namespace {

std::string at(const std::string& file, const YAML::Node& n) {
  return file + ":" + std::to_string(n.Mark().line + 1);
}

Result<double> yamlNumber(const YAML::Node& map, const char* key, const std::string& file,
                          const std::string& section) {
  const YAML::Node n = map[key];
  if (!n) return makeError(at(file, map) + ": field '" + section + key + "' is missing");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return makeError(at(file, n) + ": field '" + section + key + "' is not a number");
  }
}

/// A number that must be finite and, with `positive`, greater than zero: a zero focal length
/// or marker side would only fail later, far from the file.
Result<double> yamlFiniteNumber(const YAML::Node& map, const char* key, const std::string& file,
                                const std::string& section, bool positive) {
  auto x = yamlNumber(map, key, file, section);
  if (!x) return x;
  if (!std::isfinite(*x) || (positive && *x <= 0.0))
    return makeError(at(file, map[key]) + ": field '" + section + key + "': must be " +
                     (positive ? "a positive " : "a ") + "finite number (got " + map[key].as<std::string>("?") + ")");
  return x;
}

/// An image dimension: an integer greater than zero.
Result<unsigned> yamlImageSize(const YAML::Node& map, const char* key, const std::string& file,
                               const std::string& section) {
  const YAML::Node n = map[key];
  if (!n) return makeError(at(file, map) + ": field '" + section + key + "' is missing");
  long long v = 0;
  try {
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    return makeError(at(file, n) + ": field '" + section + key + "' is not an integer");
  }
  if (v <= 0 || v > 1000000)
    return makeError(at(file, n) + ": field '" + section + key + "': must be a positive number of pixels (got " +
                     std::to_string(v) + ")");
  return static_cast<unsigned>(v);
}

}  // namespace

Result<Dataset> readAirgroundDataset(const std::string& dir) {
  const std::string file = (fs::path(dir) / kDatasetYaml).string();
  if (!fs::exists(file)) return makeError(file + ": missing (not an airground dataset)");
  YAML::Node y;
  try {
    y = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    return makeError(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!y.IsMap()) return makeError(file + ": not a YAML map");
  if (!y["format"] || y["format"].as<std::string>("") != "airground-dataset")
    return makeError(file + ": field 'format' must be 'airground-dataset'");
  Dataset d;
  d.root = dir;
  int version = -1;
  try {
    version = y["version"].as<int>();
  } catch (const YAML::Exception&) {
    return makeError(file + ": field 'version' is missing or not an integer");
  }
  if (version != kDatasetFormatVersion)
    return makeError(at(file, y["version"]) + ": format version " + std::to_string(version) +
                     " is not supported (this airground reads version " +
                     std::to_string(kDatasetFormatVersion) + ")");
  d.info.version = version;
  if (const YAML::Node c = y["camera"]) {
    if (!c.IsMap()) return makeError(at(file, c) + ": field 'camera' must be a map");
    DatasetCamera cam;
    double v[6] = {0, 0, 0, 0, 0, 0};
    const char* keys[] = {"px", "py", "u0", "v0"};
    for (int k = 0; k < 4; ++k) {
      auto x = yamlFiniteNumber(c, keys[k], file, "camera.", /*positive=*/k < 2);  // px, py > 0
      if (!x) return x.error();
      v[k] = *x;
    }
    auto width = yamlImageSize(c, "width", file, "camera.");
    if (!width) return width.error();
    auto height = yamlImageSize(c, "height", file, "camera.");
    if (!height) return height.error();
    cam.width = *width;
    cam.height = *height;
    const std::string model = c["model"].as<std::string>("pinhole");
    if (model == "visp_kud") {
      auto kud = yamlFiniteNumber(c, "kud", file, "camera.", false);
      auto kdu = yamlFiniteNumber(c, "kdu", file, "camera.", false);
      if (!kud) return kud.error();
      if (!kdu) return kdu.error();
      cam.intrinsics.initPersProjWithDistortion(v[0], v[1], v[2], v[3], *kud, *kdu);
    } else if (model == "pinhole") {
      cam.intrinsics.initPersProjWithoutDistortion(v[0], v[1], v[2], v[3]);
    } else {
      return makeError(at(file, c["model"]) + ": field 'camera.model': unknown model '" + model +
                       "' (expected pinhole or visp_kud)");
    }
    d.info.camera = cam;
  }
  const YAML::Node markers = y["markers"];
  if (markers && !markers.IsMap()) return makeError(at(file, markers) + ": field 'markers' must be a map");
  if (!markers || !markers["dictionary"])
    return makeError(file + ": field 'markers.dictionary' is missing");
  // A dictionary name as recorded -> (the name to use, whether it is known). A dictionary file
  // is named relative to the dataset folder (DatasetWriter copies it there). Every marker of
  // every frame names its dictionary, nearly always the same one: each name is looked up once.
  std::map<std::string, std::pair<std::string, bool>> dictionaries;
  auto lookUp = [&dir, &dictionaries](const std::string& name) -> const std::pair<std::string, bool>& {
    auto it = dictionaries.find(name);
    if (it != dictionaries.end()) return it->second;
    std::error_code ec;
    const fs::path in_dataset = fs::path(dir) / name;
    const std::string used = !name.empty() && !perception::predefinedDictionary(name).ok() &&
                                     fs::path(name).is_relative() && fs::is_regular_file(in_dataset, ec)
                                 ? in_dataset.string()
                                 : name;
    return dictionaries.emplace(name, std::make_pair(used, isKnownDictionary(used))).first->second;
  };
  const auto& dataset_dictionary = lookUp(markers["dictionary"].as<std::string>(""));
  d.info.dictionary = dataset_dictionary.first;
  if (!dataset_dictionary.second)
    return makeError(at(file, markers["dictionary"]) + ": field 'markers.dictionary': unknown dictionary '" +
                     d.info.dictionary + "'");
  auto side = yamlFiniteNumber(markers, "side_m", file, "markers.", /*positive=*/true);
  if (!side) return side.error();
  d.info.marker_side_m = *side;
  if (const YAML::Node m = y["made_by"]) {
    if (!m.IsMap()) return makeError(at(file, m) + ": field 'made_by' must be a map");
    for (const auto& kv : m)
      d.info.made_by.emplace_back(kv.first.as<std::string>(""), kv.second.as<std::string>(""));
  }

  if (y["ground_truth"] && y["ground_truth"].as<std::string>("") == "none") {
    // A recording: its images, in name order, without ground truth.
    d.info.has_ground_truth = false;
    auto images = listImages((fs::path(dir) / kImagesFolder).string());
    if (!images) return images.error();
    for (std::string& image : *images) d.frames.push_back({std::move(image), std::nullopt});
    return d;
  }
  const std::string truth_file = (fs::path(dir) / kGroundTruthFile).string();
  std::ifstream in(truth_file);
  if (!in) return makeError(truth_file + ": missing or unreadable");
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::string where = truth_file + ":" + std::to_string(n);
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) {
      d.skipped.push_back({where + ": not valid JSON"});
      continue;
    }
    if (!j.contains("image") || !j["image"].is_string()) {
      d.skipped.push_back({where + ": field 'image' is missing or not a string"});
      continue;
    }
    auto truth = frameTruthFromJson(j);
    if (!truth) {
      d.skipped.push_back({where + ": " + truth.error().message});
      continue;
    }
    bool bad_dictionary = false;
    for (MarkerTruth& m : truth->markers) {
      const auto& [used, known] = lookUp(m.dictionary);
      m.dictionary = used;
      if (!m.dictionary.empty() && !known) {
        d.skipped.push_back({where + ": unknown dictionary '" + m.dictionary + "'"});
        bad_dictionary = true;
        break;
      }
    }
    if (bad_dictionary) continue;
    const std::string image = (fs::path(dir) / j["image"].get<std::string>()).string();
    if (!fs::exists(image)) {
      d.skipped.push_back({image + ": missing (" + where + ")"});
      continue;
    }
    d.frames.push_back({image, std::move(*truth)});
  }
  return d;
}

}  // namespace airground::datasets
