#include "airground/datasets/dataset_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>

#include "airground/datasets/dataset_format.h"
#include "airground/perception/apriltag_detector.h"

namespace airground::datasets {
namespace fs = std::filesystem;

namespace {

struct BenchmarkFamily {
  const char* file;        // "tag36_11"
  const char* dictionary;  // our name of the family
  double black_fraction;   // black square side over the full tag side (ViSP's test)
};

constexpr BenchmarkFamily kFamilies[] = {
    {"tag16_05", "APRILTAG_16h5", 6.0 / 8},     {"tag25_09", "APRILTAG_25h9", 7.0 / 9},
    {"tag36_11", "APRILTAG_36h11", 8.0 / 10},   {"tag21_07", "APRILTAG_circle21h7", 5.0 / 9},
    {"tag49_12", "APRILTAG_circle49h12", 5.0 / 11}, {"tag48_12", "APRILTAG_custom48h12", 6.0 / 10},
    {"tag41_12", "APRILTAG_standard41h12", 5.0 / 9}, {"tag52_13", "APRILTAG_standard52h13", 6.0 / 10}};

constexpr double kBenchmarkTagSide = 0.25;  // ids 0–2; ids 3–4 are half
constexpr int kBenchmarkTags = 5;

Result<vpHomogeneousMatrix> readMatrixFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) return makeError(path + ": missing or unreadable");
  vpHomogeneousMatrix M;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c)
      if (!(f >> M[r][c]))
        return makeError(path + ":" + std::to_string(r + 1) + ": expected 4 numbers per row of a 4×4 matrix");
  return M;
}

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".pgm", ".ppm", ".bmp", ".tif", ".tiff"})
    if (ext == e) return true;
  return false;
}

}  // namespace

Result<Dataset> readVispAprilTagBenchmark(const std::string& dir) {
  Dataset d;
  d.root = dir;
  d.info.layout = "visp-apriltag-benchmark";
  DatasetCamera cam;
  // ViSP's test renders with u0 = 320, v0 = 240 in the AprilTag/vpImageSimulator pixel
  // convention (the centre of pixel (0,0) at (0.5, 0.5)); in ours, half a pixel less, as
  // the corners below (their file agrees with this projection to 0.15 px on average).
  cam.intrinsics.initPersProjWithoutDistortion(700.0, 700.0, 320.0 - perception::kAprilTagPixelCentre,
                                               240.0 - perception::kAprilTagPixelCentre);
  cam.width = 640;
  cam.height = 480;
  d.info.camera = cam;
  d.info.dictionary = "APRILTAG_36h11";
  d.info.marker_side_m = kBenchmarkTagSide * 0.8;
  d.info.made_by = {{"source", "visp-images-data AprilTag/benchmark"}};
  std::map<int, vpHomogeneousMatrix> poses;
  for (int id = 0; id < kBenchmarkTags; ++id) {
    auto M = readMatrixFile((fs::path(dir) / ("cMo_" + std::to_string(id) + ".txt")).string());
    if (!M) return M.error();
    poses[id] = *M;
  }
  for (const BenchmarkFamily& fam : kFamilies) {
    const std::string image = (fs::path(dir) / (std::string(fam.file) + "_640x480.png")).string();
    const std::string corners_file = (fs::path(dir) / ("corners_" + std::string(fam.file) + ".txt")).string();
    if (!fs::exists(image)) continue;  // ViSP ships the big families only with some builds
    std::ifstream in(corners_file);
    if (!in) {
      d.skipped.push_back({corners_file + ": missing (" + image + " has no ground truth)"});
      continue;
    }
    FrameTruth truth;  // the camera is the reference frame: iTc = identity
    std::string error;
    for (int k = 0; k < kBenchmarkTags && error.empty(); ++k) {
      int id = -1;
      double uv[8];
      if (!(in >> id)) {
        error = corners_file + ": expected " + std::to_string(kBenchmarkTags) + " tags, found " + std::to_string(k);
        break;
      }
      for (double& x : uv)
        if (!(in >> x)) error = corners_file + ": tag " + std::to_string(id) + ": expected 8 corner coordinates";
      if (!error.empty()) break;
      if (!poses.count(id)) {
        error = corners_file + ": tag id " + std::to_string(id) + " has no cMo_" + std::to_string(id) + ".txt";
        break;
      }
      MarkerTruth m;
      m.id = id;
      m.dictionary = fam.dictionary;
      m.side_m = (id >= 3 ? 0.5 : 1.0) * kBenchmarkTagSide * fam.black_fraction;
      // ViSP lists BL, BR, TR, TL of the tag (whose frame is ours); ours run TL, TR, BR, BL.
      // In AprilTag's pixel convention (perception/apriltag_detector.h): shifted to ours.
      for (int c = 0; c < 4; ++c)
        m.corners[c].set_uv(uv[2 * (3 - c)] - perception::kAprilTagPixelCentre,
                            uv[2 * (3 - c) + 1] - perception::kAprilTagPixelCentre);
      m.cTm = poses[id];
      m.iTm = poses[id];
      m.fully_visible = true;
      truth.markers.push_back(m);
    }
    if (!error.empty()) {
      d.skipped.push_back({error});
      continue;
    }
    d.frames.push_back({image, truth});
  }
  if (d.frames.empty() && d.skipped.empty())
    return makeError(dir + ": no tag*_640x480.png images (not a ViSP AprilTag benchmark folder)");
  return d;
}

Result<Dataset> readImageFolder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return makeError(dir + ": not a folder");
  Dataset d;
  d.root = dir;
  d.info.layout = "images";
  d.info.has_ground_truth = false;
  auto images = listImages(dir);
  if (!images) return images.error();
  for (std::string& i : *images) d.frames.push_back({std::move(i), std::nullopt});
  return d;
}

Result<std::vector<std::string>> listImages(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return makeError(dir + ": not a folder");
  std::vector<std::string> images;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && isImageFile(e.path())) images.push_back(e.path().string());
  if (ec) return makeError(dir + ": cannot list (" + ec.message() + ")");
  std::sort(images.begin(), images.end());
  if (images.empty()) return makeError(dir + ": no images (png, jpg, pgm, ppm, bmp, tif)");
  return images;
}

Result<Dataset> loadDataset(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return makeError(dir + ": not a folder");
  if (fs::exists(fs::path(dir) / kDatasetYaml)) return readAirgroundDataset(dir);
  // dataset generate and live --record write dataset.yaml last: without it, they did not finish.
  for (const char* partial : {kGroundTruthFile, "detections.jsonl"})
    if (fs::exists(fs::path(dir) / partial, ec))
      return makeError((fs::path(dir) / kDatasetYaml).string() + ": missing beside " + partial +
                       ": an incomplete dataset (its generate or record did not finish)");
  if (fs::exists(fs::path(dir) / "cMo_0.txt")) return readVispAprilTagBenchmark(dir);
  Result<Dataset> images = readImageFolder(dir);
  // A folder that is none of the three: name what each layout needs.
  if (!images)
    return makeError(dir + ": no " + std::string(kDatasetYaml) +
                     " (an airground dataset), no cMo_0.txt (the ViSP AprilTag benchmark) and no images "
                     "(png, jpg, pgm, ppm, bmp, tif)");
  return images;
}

}  // namespace airground::datasets
