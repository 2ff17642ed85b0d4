#pragma once
// `airground detect IMAGE... [--detector robust|opencv|aruco2014|apriltag] [--dict 4X4_50]
//  [--marker-size METRES] [--camera FILE] [--altitude METRES | --marker-px PIXELS]
//  [--debug DIR]`
// One JSON object per image and line on `out`:
//   {"image": PATH, "ms": DETECTION_MS, "detections": [{"id": N, "corners": [[u,v]×4],
//    "ambiguous": BOOL, "pose": {"t": [x,y,z], "R": [9, row-major]}}]}
// "pose" only with --camera and --marker-size; "ms" times detection and decoding alone.
// --debug DIR writes the robust detector's stages of each image (detect_debug.h) into DIR,
// or DIR/NNN_<name> per image when there are several.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace airground::perception {

struct DetectOptions {
  std::vector<std::string> images;
  std::string detector = "robust";
  std::string dictionary;  ///< empty: 4X4_50 (36h11 for apriltag)
  std::optional<double> marker_size_m;
  std::string camera_file;
  std::optional<double> altitude_m;
  std::optional<double> marker_px;
  std::string debug_dir;  ///< empty: no debug output
};

/// Runs `detect`: a bad image gets one line on `err` and the next image is processed; a bad
/// dictionary, camera file, --debug folder or option stops before any image. Returns 0 when
/// every image was processed, 1 when some image failed, 2 on a bad setup.
int runDetect(const DetectOptions& options, std::ostream& out, std::ostream& err);

/// Registers `detect` on app; its run writes its status into exit_code.
void addDetectCommand(CLI::App& app, int& exit_code);

}  // namespace airground::perception
