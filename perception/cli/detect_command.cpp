#include "detect_command.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "airground/perception/camera_file.h"
#include "airground/perception/detection_debug.h"
#include "airground/perception/image_file.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/marker_pose.h"
#include "airground/perception/robust_marker_detector.h"
#include "detect_debug.h"

namespace airground::perception {
namespace {

nlohmann::json detectionJson(const MarkerDetection& d) {
  nlohmann::json j;
  j["id"] = d.id;
  nlohmann::json corners = nlohmann::json::array();
  for (const vpImagePoint& c : d.corners) corners.push_back({c.get_u(), c.get_v()});
  j["corners"] = corners;
  j["bit_errors"] = d.bit_errors;
  if (d.corner_confidence) j["corner_confidence"] = d.cornerConfidenceRounded();
  j["ambiguous"] = d.ambiguous;
  if (d.cMo) {
    const vpHomogeneousMatrix& M = *d.cMo;
    j["pose"]["t"] = {M[0][3], M[1][3], M[2][3]};
    nlohmann::json R = nlohmann::json::array();
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned c = 0; c < 3; ++c) R.push_back(M[r][c]);
    j["pose"]["R"] = R;
    j["reprojection_error_px"] = d.reprojection_error_px;
  }
  return j;
}

// The debug folder of the k-th image (0-based) of n: DIR itself for one image, else
// DIR/<k+1, three digits>_<file name without extension>.
std::string debugFolder(const std::string& dir, size_t k, size_t n, const std::string& path) {
  if (n == 1) return dir;
  std::ostringstream name;
  name << std::setw(3) << std::setfill('0') << k + 1 << '_' << std::filesystem::path(path).stem().string();
  return (std::filesystem::path(dir) / name.str()).string();
}

}  // namespace

int runDetect(const DetectOptions& options, std::ostream& out, std::ostream& err) {
  const std::string prefix = "airground detect: ";
  auto positive = [](const std::optional<double>& v) { return !v || (std::isfinite(*v) && *v > 0.0); };
  for (const auto& [name, value] : {std::pair{"--marker-size", options.marker_size_m},
                                    std::pair{"--altitude", options.altitude_m},
                                    std::pair{"--marker-px", options.marker_px}}) {
    if (!positive(value)) {
      err << prefix << name << " must be positive and finite\n";
      return 2;
    }
  }
  std::optional<CameraModel> camera;
  if (!options.camera_file.empty()) {
    const Result<CameraModel> read = readCameraFile(options.camera_file);
    if (!read) {
      err << prefix << read.error().message << "\n";
      return 2;
    }
    camera = *read;
  }

  DetectorChoice choice;
  choice.detector = options.detector;
  choice.dictionary = options.dictionary;
  if (options.marker_px) {
    choice.expected_side_px = *options.marker_px;
  } else if (options.altitude_m) {
    if (!camera || !options.marker_size_m) {
      err << prefix << "--altitude needs --camera and --marker-size (a = f·d/z)\n";
      return 2;
    }
    const double f = 0.5 * (camera->intrinsics.get_px() + camera->intrinsics.get_py());
    choice.expected_side_px = f * *options.marker_size_m / *options.altitude_m;
  }
  const auto detector = makeMarkerDetector(choice);
  if (!detector) {
    err << prefix << detector.error().message << "\n";
    return 2;
  }
  // --debug records the robust detector's stages; the others have none to show.
  const auto* robust = dynamic_cast<const RobustMarkerDetector*>(detector->get());
  if (!options.debug_dir.empty()) {
    if (!robust) {
      err << prefix << "--debug: only the robust detector has stages to show, not --detector "
          << options.detector << "\n";
      return 2;
    }
    if (const Status ready = prepareDebugFolder(options.debug_dir); !ready) {
      err << prefix << "--debug: " << ready.error().message << "\n";
      return 2;
    }
  }

  int status = 0;
  bool warmed_up = false;
  for (size_t k = 0; k < options.images.size(); ++k) {
    const std::string& path = options.images[k];
    const Result<vpImage<unsigned char>> image = readGreyImage(path);
    if (!image) {
      err << prefix << image.error().message << "\n";
      status = 1;
      continue;
    }
    if (camera && camera->width != 0 &&
        (image->getWidth() != camera->width || image->getHeight() != camera->height)) {
      err << prefix << path << ": image is " << image->getWidth() << "x" << image->getHeight()
          << " but camera file " << options.camera_file << " is for " << camera->width << "x"
          << camera->height << "\n";
      status = 1;
      continue;
    }
    if (choice.expected_side_px &&
        *choice.expected_side_px > std::hypot(image->getWidth(), image->getHeight())) {
      err << prefix << path << ": " << (options.marker_px ? "--marker-px" : "--altitude")
          << " gives a marker side of " << *choice.expected_side_px << " px, longer than the image's diagonal\n";
      status = 1;
      continue;
    }
    if (const Status takes = (*detector)->checkImage(image->getWidth(), image->getHeight()); !takes) {
      err << prefix << path << ": " << takes.error().message << "\n";
      status = 1;
      continue;
    }
    std::chrono::steady_clock::time_point start, stop;
    std::vector<MarkerDetection> detections;
    try {  // a library failure on one image (OpenCV, ViSP) must not lose the others
      // The first detection also pays one-time set-up (OpenCV's thread pool, first
      // allocations): run it once untimed, so that `ms` is the detection alone.
      if (!warmed_up) (*detector)->detect(*image);
      warmed_up = true;
      start = std::chrono::steady_clock::now();
      (*detector)->detect(*image);
      stop = std::chrono::steady_clock::now();
      detections = (*detector)->detections();
      if (camera && options.marker_size_m) addMarkerPoses(detections, *options.marker_size_m, *camera);
      if (!options.debug_dir.empty()) {
        // A run of its own, so that `ms` is the detection without the recording.
        RobustDetectionDebug debug;
        const cv::Mat grey(static_cast<int>(image->getHeight()), static_cast<int>(image->getWidth()),
                           CV_8UC1, const_cast<unsigned char*>(image->bitmap));
        robust->detectOnGrey(grey, &debug);
        const Status written = writeDetectionDebug(
            debugFolder(options.debug_dir, k, options.images.size(), path), grey, debug);
        if (!written) {
          err << prefix << path << ": --debug: " << written.error().message << "\n";
          status = 1;
        }
      }
    } catch (const std::exception& e) {
      err << prefix << path << ": detection failed: " << oneLine(e.what()) << "\n";
      status = 1;
      continue;
    }

    nlohmann::json line;
    line["image"] = path;
    line["ms"] = std::chrono::duration<double, std::milli>(stop - start).count();
    line["detections"] = nlohmann::json::array();
    for (const MarkerDetection& d : detections) line["detections"].push_back(detectionJson(d));
    out << line.dump() << "\n" << std::flush;
  }
  return status;
}

void addDetectCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DetectOptions>();
  CLI::App* cmd = app.add_subcommand("detect", "Detect fiducial markers in images (JSON lines)");
  cmd->add_option("images", options->images, "Images to read (PNG, PGM, JPEG, …)")
      ->required();
  cmd->add_option("--detector", options->detector,
                  "robust | opencv | aruco2014 (cv::aruco with the paper's [9] single threshold) | apriltag")
      ->check(CLI::IsMember(detectorNames()))
      ->capture_default_str();
  cmd->add_option("--dict", options->dictionary,
                  "ArUco dictionary (4X4_50, …, ARUCO_ORIGINAL, APRILTAG_36h11) or dictionary "
                  "file; AprilTag family for --detector apriltag [default: 4X4_50 / 36h11]");
  cmd->add_option("--marker-size", options->marker_size_m, "Marker side in metres (for pose)");
  cmd->add_option("--camera", options->camera_file,
                  "Camera file: ViSP camera XML or OpenCV YAML (for pose)");
  auto* altitude =
      cmd->add_option("--altitude", options->altitude_m, "Camera height over the markers (m)");
  auto* marker_px = cmd->add_option("--marker-px", options->marker_px,
                                    "Expected marker side in pixels (instead of --altitude)");
  altitude->excludes(marker_px);
  cmd->add_option("--debug", options->debug_dir,
                  "Folder for the robust detector's stages of each image (pictures, timings.json)");
  cmd->callback([options, &exit_code] { exit_code = runDetect(*options, std::cout, std::cerr); });
}

}  // namespace airground::perception
