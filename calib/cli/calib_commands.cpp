#include "calib_commands.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include <opencv2/core/persistence.hpp>

#include "airground/perception/camera_file.h"

#include "calib_cli.h"

namespace airground::calib {

void addCalibCommands(CLI::App& app, CLI::App& /*bench*/, int& exit_code) {
  CLI::App* calib = app.add_subcommand("calib", "Camera calibration: intrinsics, camera-to-body extrinsics, synthetic data");
  calib->require_subcommand(1);
  addIntrinsicsCommand(*calib, exit_code);
  addExtrinsicsCommand(*calib, exit_code);
  addSynthCommand(*calib, exit_code);
}

void PatternOptions::addTo(CLI::App& command, bool required) {
  auto* p = command.add_option("--pattern", pattern, "chessboard | circles | charuco");
  auto* c = command.add_option("--cols", spec.cols, "chessboard inner corners, circles, or charuco squares across");
  auto* r = command.add_option("--rows", spec.rows, "the same down");
  auto* s = command.add_option("--square", spec.square_m, "square side or circle spacing, metres");
  command.add_option("--marker", spec.marker_m, "charuco marker side, metres");
  command.add_option("--dict", spec.dictionary, "charuco dictionary (OpenCV name, e.g. DICT_4X4_50)");
  if (required) {
    p->required();
    c->required();
    r->required();
    s->required();
  } else {
    p->capture_default_str();
    c->capture_default_str();
    r->capture_default_str();
    s->capture_default_str();
  }
}

Result<PatternSpec> PatternOptions::resolve() const {
  auto kind = parsePatternKind(pattern);
  if (!kind) return kind.error();
  PatternSpec resolved = spec;
  resolved.kind = *kind;
  if (Status valid = validatePattern(resolved); !valid) return valid.error();
  return resolved;
}

Status writeVispCamera(const std::string& path, const vpCameraParameters& cam, cv::Size size,
                       const std::string& camera_name) {
  // vpXmlParserCamera appends to an existing file and refuses a duplicate name: start afresh.
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  perception::CameraModel model;
  model.intrinsics = cam;
  model.width = static_cast<unsigned>(size.width);
  model.height = static_cast<unsigned>(size.height);
  return perception::writeVispCameraXml(path, model, camera_name);
}

Status writeOpenCvCamera(const std::string& path, const PinholeCamera& camera,
                         std::optional<double> avg_reprojection_error_px) {
  if (Status s = perception::writeOpenCvCameraYaml(path, cameraModelFromPinhole(camera)); !s) return s;
  if (!avg_reprojection_error_px) return okStatus();
  try {
    cv::FileStorage fs(path, cv::FileStorage::APPEND | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return makeError(path + ": cannot write camera file");
    fs << "avg_reprojection_error" << *avg_reprojection_error_px;
  } catch (const cv::Exception&) {
    return makeError(path + ": cannot write camera file");
  }
  return okStatus();
}

Result<PinholeCamera> readCamera(const std::string& path) {
  auto model = perception::readCameraFile(path);
  if (!model) return model.error();
  auto camera = pinholeFromCameraModel(*model);
  if (!camera) return makeError(path + ": " + camera.error().message);
  return camera;
}

int runGuarded(const std::string& command, const std::function<int()>& run) {
  try {
    return run();
  } catch (const std::exception& e) {
    std::cerr << command << ": " << oneLine(e.what()) << "\n";  // OpenCV's messages span lines
  } catch (...) {
    std::cerr << command << ": unexpected error\n";
  }
  return 1;
}

void showProgress(size_t k, size_t n, const std::string& what) {
  if (!::isatty(STDERR_FILENO)) return;
  std::fprintf(stderr, "\r\033[K[%zu/%zu] %s", k, n, what.c_str());
  if (k == n) std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

}  // namespace airground::calib
