#pragma once
// Pieces the calib subcommands share: their registration functions, camera files, and
// terminal progress.

#include <functional>
#include <optional>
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

/// Camera files through the perception library (perception/camera_file.h), which
/// `airground detect --camera` and the mission read: ViSP camera XML (overwritten, not
/// appended to) and OpenCV YAML.
Status writeVispCamera(const std::string& path, const vpCameraParameters& cam, cv::Size size,
                       const std::string& camera_name);
/// With `avg_reprojection_error_px`, the calibration's global RMS is written as
/// `avg_reprojection_error`, as OpenCV's calibration sample writes it (the readers ignore it).
Status writeOpenCvCamera(const std::string& path, const PinholeCamera& camera,
                         std::optional<double> avg_reprojection_error_px = std::nullopt);
/// Either format; errors name the file.
Result<PinholeCamera> readCamera(const std::string& path);

/// Runs a subcommand; an exception that escapes it (a library failing on input it should
/// have refused) becomes a one-line error on stderr and exit status 1, never an abort.
int runGuarded(const std::string& command, const std::function<int()>& run);

/// "\r[k/n] what" on stderr when it is a terminal; nothing otherwise.
void showProgress(size_t k, size_t n, const std::string& what);

}  // namespace airground::calib
