#include "dataset_folder.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "airground/datasets/dataset_format.h"
#include "process_temp_dir.h"

namespace airground::fuzz {

const char* const kValidDatasetYaml =
    "format: airground-dataset\nversion: 1\ncamera:\n  width: 32\n  height: 24\n  model: pinhole\n"
    "  px: 40.0\n  py: 40.0\n  u0: 15.5\n  v0: 11.5\nmarkers:\n  dictionary: 4X4_50\n  side_m: 0.1\n"
    "made_by:\n  tool: fuzz\nframes: 1\nimages: images\nground_truth: ground_truth.jsonl\n";

const char* const kValidTruthLine =
    R"({"frame": 0, "image": "images/000000.png", "iTc": [1,0,0,0, 0,1,0,0, 0,0,1,2, 0,0,0,1], )"
    R"("conditions": {"blur_sigma_px": 0.6, "noise_sigma": 1.7, "motion_blur_px": 0.0, "illumination_gradient": 0.0}, )"
    R"("markers": [{"id": 7, "dictionary": "4X4_50", "side_m": 0.1, "corners": [[10,6],[20,6],[20,16],[10,16]], )"
    R"("cTm": [1,0,0,0, 0,1,0,0, 0,0,1,2, 0,0,0,1], "iTm": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], )"
    R"("fully_visible": true, "occluded_fraction": 0.0, "perturbations": []}]})"
    "\n";

namespace {

void writeOrAbort(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

}  // namespace

std::string datasetFolderWith(const std::string& file, const std::string& content) {
  const auto dir = test::processTempDir() / "dataset";
  const auto images = dir / datasets::kImagesFolder;
  if (!std::filesystem::exists(images / "000000.png")) {
    std::filesystem::create_directories(images);
    cv::imwrite((images / "000000.png").string(), cv::Mat(24, 32, CV_8UC1, cv::Scalar(128)));
  }
  writeOrAbort((dir / datasets::kDatasetYaml).string(),
               file == datasets::kDatasetYaml ? content : std::string(kValidDatasetYaml));
  writeOrAbort((dir / datasets::kGroundTruthFile).string(),
               file == datasets::kGroundTruthFile ? content : std::string(kValidTruthLine));
  return dir.string();
}

}  // namespace airground::fuzz
