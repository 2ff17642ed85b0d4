#include "airground/datasets/dataset_format.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include <signal.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpXmlParserCamera.h>
#include <yaml-cpp/yaml.h>

#include "airground/core/input_file.h"
#include "airground/core/yaml_reader.h"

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
  // JSON, through which the numbers are formatted, writes NaN as null: refuse it here rather
  // than write a file its own reader refuses.
  std::vector<std::pair<const char*, double>> numbers = {{"markers.side_m", info.marker_side_m}};
  if (info.camera) {
    const vpCameraParameters& c = info.camera->intrinsics;
    numbers.insert(numbers.end(), {{"camera.px", c.get_px()}, {"camera.py", c.get_py()}, {"camera.u0", c.get_u0()},
                                   {"camera.v0", c.get_v0()}, {"camera.kud", c.get_kud()}, {"camera.kdu", c.get_kdu()}});
  }
  for (const auto& [field, value] : numbers)
    if (!std::isfinite(value)) return makeError(path + ": cannot write field '" + field + "': not a finite number");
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
  return writeFileAtomically(path, std::string("# airground dataset (docs/datasets.md)\n") + out.c_str() + "\n");
}

namespace {

/// Removes the staging folders `prefix`PID in folder whose process PID is gone: what a
/// generate killed halfway (SIGKILL, a power cut) left behind. A staging folder of a
/// generate still running (kill(PID, 0) succeeds or is refused) is left alone.
void removeAbandonedStaging(const fs::path& folder, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    if (file.size() <= prefix.size() || file.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = file.substr(prefix.size());
    if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || (pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM))) continue;
    std::error_code remove_ec;
    fs::remove_all(it->path(), remove_ec);
  }
}

}  // namespace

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
  const fs::path folder = parent.empty() ? fs::path(".") : parent;
  const std::string prefix = "." + name.string() + ".partial-";
  const fs::path staging = folder / (prefix + std::to_string(::getpid()));
  removeAbandonedStaging(folder, prefix);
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

// The ranges of docs/datasets.md: those of the camera files (docs/perception.md).
constexpr double kMinFocal = 1.0, kMaxFocal = 1e6, kMaxDistortion = 10.0;
constexpr long long kMaxImageSide = 32767, kMaxFrames = 100000000;

/// What dataset.yaml says (inside readYaml: throws YamlFailure naming file, line, field).
struct DatasetYaml {
  DatasetInfo info;
  std::string dictionary;  ///< as recorded
  int dictionary_line = 0;
  std::size_t frames = 0;
  std::string frames_where;  ///< file:line of 'frames', for the incomplete-dataset error
  std::string images = kImagesFolder;
  std::string ground_truth = kGroundTruthFile;
};

DatasetYaml readDatasetYaml(YamlMap top) {
  DatasetYaml y;
  const YamlNode format = top.get("format");
  if (format.string(64) != "airground-dataset") format.fail("must be 'airground-dataset', got " + format.shown());
  const YamlNode version = top.get("version");
  y.info.version = static_cast<int>(version.integer(-1000000, 1000000));
  if (y.info.version != kDatasetFormatVersion)
    throw YamlFailure{version.where() + ": format version " + std::to_string(y.info.version) +
                      " is not supported (this airground reads version " + std::to_string(kDatasetFormatVersion) + ")"};
  if (auto c = top.optionalMap("camera")) {
    DatasetCamera cam;
    cam.width = static_cast<unsigned>(c->integer("width", 1, kMaxImageSide));
    cam.height = static_cast<unsigned>(c->integer("height", 1, kMaxImageSide));
    const double px = c->number("px", kMinFocal, kMaxFocal), py = c->number("py", kMinFocal, kMaxFocal);
    const double u0 = c->number("u0", 0.0, cam.width), v0 = c->number("v0", 0.0, cam.height);
    const YamlNode model = c->optional("model").value_or(c->node());
    const std::string name = c->string("model", "pinhole", 64);
    if (name == "visp_kud") {
      const double kud = c->number("kud", -kMaxDistortion, kMaxDistortion);
      const double kdu = c->number("kdu", -kMaxDistortion, kMaxDistortion);
      cam.intrinsics.initPersProjWithDistortion(px, py, u0, v0, kud, kdu);
    } else if (name == "pinhole") {
      cam.intrinsics.initPersProjWithoutDistortion(px, py, u0, v0);
    } else {
      model.fail("unknown model " + quotedValue(name) + " (expected pinhole or visp_kud)");
    }
    c->finish();
    y.info.camera = cam;
  }
  YamlMap markers = top.map("markers");
  const YamlNode dictionary = markers.get("dictionary");
  y.dictionary = dictionary.string(4096);
  y.dictionary_line = dictionary.line();
  y.info.marker_side_m = markers.number("side_m", 1e-4, 100.0);
  markers.finish();
  if (auto m = top.optionalMap("made_by"))
    for (const std::string& key : m->keys()) y.info.made_by.emplace_back(key, m->get(key).string());
  // DatasetWriter writes dataset.yaml last, with the frame count: the count tells a complete
  // dataset from one whose run was cut.
  const YamlNode frames = top.get("frames");
  y.frames = static_cast<std::size_t>(frames.integer(0, kMaxFrames));
  y.frames_where = frames.where();
  if (auto images = top.optional("images")) {
    y.images = images->string(256);
    if (y.images != kImagesFolder) images->fail("must be '" + std::string(kImagesFolder) + "', got " + images->shown());
  }
  if (auto truth = top.optional("ground_truth")) {
    y.ground_truth = truth->string(256);
    if (y.ground_truth != kGroundTruthFile && y.ground_truth != "none")
      truth->fail("must be '" + std::string(kGroundTruthFile) + "' or 'none', got " + truth->shown());
  }
  top.finish();
  return y;
}

Error incompleteDataset(const std::string& frames_where, std::size_t recorded, std::size_t found,
                        const std::string& what) {
  return makeError(frames_where + ": field 'frames' is " + std::to_string(recorded) + " but there are " +
                   std::to_string(found) + " " + what + " (an incomplete or cut dataset)");
}

/// root/name when name is a relative path that stays inside root once '..' and links are
/// resolved; a dataset's truth must not make eval read files elsewhere.
Result<std::string> pathInside(const std::string& dir, const fs::path& root, const std::string& name) {
  const fs::path p(name);
  if (name.empty() || p.is_absolute()) return makeError(quotedValue(name, 200) + " is not a path inside the dataset folder");
  for (const fs::path& part : p.lexically_normal())
    if (part == "..") return makeError(quotedValue(name, 200) + " is not a path inside the dataset folder");
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(root / p, ec);
  if (ec) return makeError(quotedValue(name, 200) + ": " + ec.message());
  const auto [end, _] = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
  if (end != root.end()) return makeError(quotedValue(name, 200) + " leads outside the dataset folder (a link?)");
  return (fs::path(dir) / p).string();
}

}  // namespace

Result<Dataset> readAirgroundDataset(const std::string& dir) {
  const std::string file = (fs::path(dir) / kDatasetYaml).string();
  if (!fs::exists(file)) return makeError(file + ": missing (not an airground dataset)");
  auto document = YamlDocument::load(file);
  if (!document) return document.error();
  auto yaml = readYaml<DatasetYaml>([&] { return readDatasetYaml(YamlMap(document->root())); });
  if (!yaml) return yaml.error();
  Dataset d;
  d.root = dir;
  d.info = yaml->info;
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
  const auto& dataset_dictionary = lookUp(yaml->dictionary);
  d.info.dictionary = dataset_dictionary.first;
  if (!dataset_dictionary.second)
    return makeError(file + ":" + std::to_string(yaml->dictionary_line) + ": field 'markers.dictionary': unknown dictionary " +
                     quotedValue(d.info.dictionary));

  if (yaml->ground_truth == "none") {
    // A recording: its images, in name order, without ground truth.
    d.info.has_ground_truth = false;
    auto images = listImages((fs::path(dir) / kImagesFolder).string());
    if (!images) return images.error();
    if (images->size() != yaml->frames)
      return incompleteDataset(yaml->frames_where, yaml->frames, images->size(), "images in " + std::string(kImagesFolder) + "/");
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
        d.skipped.push_back({where + ": unknown dictionary " + quotedValue(m.dictionary)});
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
  if (lines != yaml->frames)
    return incompleteDataset(yaml->frames_where, yaml->frames, lines, "lines in " + truth_file);
  return d;
}

}  // namespace airground::datasets
