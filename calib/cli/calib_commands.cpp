#include "calib_commands.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include <opencv2/core/persistence.hpp>

#include <visp3/core/vpXmlParserCamera.h>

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
  vpXmlParserCamera parser;
  if (parser.save(cam, path, camera_name, static_cast<unsigned>(size.width),
                  static_cast<unsigned>(size.height)) != vpXmlParserCamera::SEQUENCE_OK) {
    return makeError(path + ": cannot write ViSP camera XML");
  }
  return okStatus();
}

Status writeOpenCvCamera(const std::string& path, const PinholeCamera& camera, double rms_px) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) return makeError(path + ": cannot open for writing");
    fs << "image_width" << camera.image_size.width;
    fs << "image_height" << camera.image_size.height;
    fs << "camera_matrix" << cv::Mat(camera.K);
    fs << "distortion_coefficients" << cv::Mat(camera.distortion).reshape(1, 1);
    fs << "avg_reprojection_error" << rms_px;
  } catch (const cv::Exception& e) {
    return makeError(path + ": " + e.msg);
  }
  return okStatus();
}

Result<PinholeCamera> readCamera(const std::string& path) {
  if (!std::filesystem::exists(path)) return makeError(path + ": camera file not found");
  if (std::filesystem::path(path).extension() == ".xml") {
    vpXmlParserCamera parser;
    vpCameraParameters cam;
    if (parser.parse(cam, path, "", vpCameraParameters::perspectiveProjWithDistortion) !=
        vpXmlParserCamera::SEQUENCE_OK) {
      return makeError(path + ": not a ViSP camera XML with a perspectiveProjWithDistortion model");
    }
    return pinholeFromVisp(cam, cv::Size(static_cast<int>(parser.getWidth()), static_cast<int>(parser.getHeight())));
  }
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return makeError(path + ": not an OpenCV YAML camera file");
    cv::Mat K, D;
    fs["camera_matrix"] >> K;
    fs["distortion_coefficients"] >> D;
    if (K.rows != 3 || K.cols != 3) return makeError(path + ": field 'camera_matrix' must be 3 x 3");
    if (D.total() != 5) return makeError(path + ": field 'distortion_coefficients' must hold 5 numbers");
    PinholeCamera camera;
    K.convertTo(K, CV_64F);
    D.convertTo(D, CV_64F);
    camera.K = cv::Matx33d(K);
    for (int i = 0; i < 5; ++i) camera.distortion[i] = D.at<double>(i);
    camera.image_size = {static_cast<int>(fs["image_width"]), static_cast<int>(fs["image_height"])};
    return camera;
  } catch (const cv::Exception& e) {
    return makeError(path + ": " + e.msg);
  }
}

void showProgress(size_t k, size_t n, const std::string& what) {
  if (!::isatty(STDERR_FILENO)) return;
  std::fprintf(stderr, "\r\033[K[%zu/%zu] %s", k, n, what.c_str());
  if (k == n) std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

}  // namespace airground::calib
