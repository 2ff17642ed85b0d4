#pragma once
// Pieces the calib subcommands share: their registration functions, camera files, and
// terminal progress.

#include <string>

#include <CLI/CLI.hpp>

#include "airground/calib/calibration_pattern.h"
#include "airground/calib/intrinsic_calibration.h"
#include "airground/calib/pinhole_camera.h"
#include "airground/core/result.h"

namespace airground::calib {

void addIntrinsicsCommand(CLI::App& calib, int& exit_code);
void addExtrinsicsCommand(CLI::App& calib, int& exit_code);
void addSynthCommand(CLI::App& calib, int& exit_code);

/// The pattern options every subcommand that sees a target takes.
struct PatternOptions {
  std::string pattern = "chessboard";
  PatternSpec spec;
  void addTo(CLI::App& command, bool required);
  Result<PatternSpec> resolve() const;
};

/// ViSP camera XML through vpXmlParserCamera (overwrites the file).
Status writeVispCamera(const std::string& path, const vpCameraParameters& cam, cv::Size size,
                       const std::string& camera_name);
/// OpenCV YAML as cv::FileStorage and OpenCV's calibration sample write it.
Status writeOpenCvCamera(const std::string& path, const PinholeCamera& camera, double rms_px);
/// Reads either format (by extension: .xml is ViSP's, otherwise OpenCV's).
Result<PinholeCamera> readCamera(const std::string& path);

/// "\r[k/n] what" on stderr when it is a terminal; nothing otherwise.
void showProgress(size_t k, size_t n, const std::string& what);

}  // namespace airground::calib
