#include "airground/datasets/dataset_format.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpXmlParserCamera.h>
#include <yaml-cpp/yaml.h>

#include "airground/core/input_file.h"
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
  return writeFileAtomically(path, "# airground dataset (docs/datasets.md)\n" + std::string(out.c_str()) + "\n");
}

DatasetWriter::DatasetWriter(std::string dir, std::string staging, DatasetInfo info)
    : dir_(std::move(dir)), staging_(std::move(staging)), info_(std::move(info)) {}

Result<DatasetWriter> DatasetWriter::create(const std::string& dir, const DatasetInfo& info) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / kDatasetYaml, ec))
    return makeError(dir + ": holds a dataset already (remove it or choose another --out)");
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    return makeError(dir + ": exists and is not an empty folder (choose another --out)");
  // Written in a hidden folder beside dir, renamed to dir by finish(): a run killed or
  // failed halfway leaves no folder that looks like a dataset.
  const fs::path target = fs::path(dir).lexically_normal();
  const fs::path name = target.has_filename() ? target.filename() : target.parent_path().filename();
  const fs::path parent = target.has_filename() ? target.parent_path() : target.parent_path().parent_path();
  const fs::path staging = (parent.empty() ? fs::path(".") : parent) /
                           ("." + name.string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging, ec);
  fs::create_directories(staging / kImagesFolder, ec);
  if (ec) return makeError(dir + ": cannot create (" + ec.message() + ")");
  DatasetWriter w(dir, staging.string(), info);
  if (!perception::predefinedDictionary(info.dictionary).ok() && fs::is_regular_file(info.dictionary, ec)) {
    const fs::path copy = staging / fs::path(info.dictionary).filename();
    fs::copy_file(info.dictionary, copy, fs::copy_options::overwrite_existing, ec);
    if (ec) return makeError(copy.string() + ": cannot copy the dictionary (" + ec.message() + ")");
    w.dictionary_given_ = info.dictionary;
    w.info_.dictionary = copy.filename().string();
  }
  const DatasetInfo& recorded = w.info_;
  if (recorded.camera) {
    vpXmlParserCamera xml;
    const std::string path = (staging / "camera.xml").string();
    if (xml.save(recorded.camera->intrinsics, path, "camera", recorded.camera->width,
                 recorded.camera->height) != vpXmlParserCamera::SEQUENCE_OK)
      return makeError(path + ": cannot write");
  }
  w.truth_ = std::make_unique<std::ofstream>(staging / kGroundTruthFile);
  if (!*w.truth_) return makeError(dir + "/" + kGroundTruthFile + ": cannot write");
  return w;
}

Status DatasetWriter::add(const vpImage<unsigned char>& image, const FrameTruth& truth) {
  const std::string name = imageName(frames_);
  cv::Mat m;
  vpImageConvert::convert(image, m);
  const std::string path = (fs::path(staging_) / name).string();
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
  if (!*truth_) return makeError(dir_ + "/" + kGroundTruthFile + ": cannot write");
  const Status yaml = writeDatasetYaml((fs::path(staging_) / kDatasetYaml).string(), info_, frames_);
  if (!yaml) return yaml;
  std::error_code ec;
  fs::rename(staging_, dir_, ec);  // replaces an empty folder
  if (ec) return makeError(dir_ + ": cannot move the finished dataset into place (" + ec.message() + "); it is in " + staging_);
  return okStatus();
}

void DatasetWriter::abandon() {
  if (truth_) truth_->close();
  std::error_code ec;
  fs::remove_all(staging_, ec);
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

/// The frame count dataset.yaml records (DatasetWriter writes it last, with the count).
Result<std::size_t> yamlFrameCount(const YAML::Node& y, const std::string& file) {
  const YAML::Node n = y["frames"];
  if (!n) return makeError(file + ": field 'frames' is missing");
  long long v = -1;
  try {
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    return makeError(at(file, n) + ": field 'frames' is not an integer");
  }
  if (v < 0) return makeError(at(file, n) + ": field 'frames': must be 0 or more (got " + std::to_string(v) + ")");
  return static_cast<std::size_t>(v);
}

Error incompleteDataset(const std::string& file, const YAML::Node& y, std::size_t recorded, std::size_t found,
                        const std::string& what) {
  return makeError(at(file, y["frames"]) + ": field 'frames' is " + std::to_string(recorded) + " but there are " +
                   std::to_string(found) + " " + what + " (an incomplete or cut dataset)");
}

/// root/name when name is a relative path that stays inside root once '..' and links are
/// resolved; a dataset's truth must not make eval read files elsewhere.
Result<std::string> pathInside(const std::string& dir, const fs::path& root, const std::string& name) {
  const fs::path p(name);
  if (name.empty() || p.is_absolute()) return makeError("'" + name + "' is not a path inside the dataset folder");
  for (const fs::path& part : p.lexically_normal())
    if (part == "..") return makeError("'" + name + "' is not a path inside the dataset folder");
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(root / p, ec);
  if (ec) return makeError("'" + name + "': " + ec.message());
  const auto [end, _] = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
  if (end != root.end()) return makeError("'" + name + "' leads outside the dataset folder (a link?)");
  return (fs::path(dir) / p).string();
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

  const std::string images_field = y["images"] ? y["images"].as<std::string>("") : kImagesFolder;
  if (images_field != kImagesFolder)
    return makeError(at(file, y["images"]) + ": field 'images': must be '" + kImagesFolder + "' (got '" +
                     images_field + "')");
  const std::string truth_field = y["ground_truth"] ? y["ground_truth"].as<std::string>("") : kGroundTruthFile;
  if (truth_field != kGroundTruthFile && truth_field != "none")
    return makeError(at(file, y["ground_truth"]) + ": field 'ground_truth': must be '" + kGroundTruthFile +
                     "' or 'none' (got '" + truth_field + "')");
  auto frames_field = yamlFrameCount(y, file);
  if (!frames_field) return frames_field.error();

  if (truth_field == "none") {
    // A recording: its images, in name order, without ground truth.
    d.info.has_ground_truth = false;
    auto images = listImages((fs::path(dir) / kImagesFolder).string());
    if (!images) return images.error();
    if (images->size() != *frames_field)
      return incompleteDataset(file, y, *frames_field, images->size(), "images in " + std::string(kImagesFolder) + "/");
    for (std::string& image : *images) d.frames.push_back({std::move(image), std::nullopt});
    return d;
  }
  const std::string truth_file = (fs::path(dir) / kGroundTruthFile).string();
  auto content = readInputFile(truth_file);  // a folder, a fifo or /dev/zero is refused by name
  if (!content) return content.error();
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(dir), ec);
  std::size_t lines = 0;
  std::istringstream in(*content);
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    ++lines;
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
    auto image = pathInside(dir, root, j["image"].get<std::string>());
    if (!image) return makeError(where + ": field 'image': " + image.error().message);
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
    if (!fs::exists(*image, ec)) {
      d.skipped.push_back({*image + ": missing (" + where + ")"});
      continue;
    }
    d.frames.push_back({*image, std::move(*truth)});
  }
  if (lines != *frames_field)
    return incompleteDataset(file, y, *frames_field, lines, "lines in " + truth_file);
  return d;
}

}  // namespace airground::datasets
