#pragma once
// A dataset in memory, whatever layout it came from: its description and its frames, each an
// image path with, when the layout has it, the ground truth. Loaders (dataset_loader.h)
// fill it; `airground dataset eval` reads it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpCameraParameters.h>

#include "airground/datasets/frame_truth.h"

namespace airground::datasets {

/// The version of the airground dataset format this code writes and reads.
inline constexpr int kDatasetFormatVersion = 1;

struct DatasetCamera {
  vpCameraParameters intrinsics;  ///< ViSP model, with or without kud/kdu distortion
  unsigned width = 0, height = 0;
};

struct DatasetInfo {
  std::string layout = "airground";  ///< "airground", "visp-apriltag-benchmark" or "images"
  int version = kDatasetFormatVersion;
  std::optional<DatasetCamera> camera;  ///< absent for a plain folder of images
  std::string dictionary;               ///< e.g. "4X4_50", "APRILTAG_36h11"
  double marker_side_m = 0.0;           ///< nominal side (each marker's truth has its own)
  /// How it was made: tool, preset, seed, frames, renderer (free-form key/value pairs).
  std::vector<std::pair<std::string, std::string>> made_by;
  /// False for a recording without ground truth (`airground live --record`): dataset.yaml
  /// says `ground_truth: none` and the frames are the images/ folder, evaluated for
  /// detections and latency only.
  bool has_ground_truth = true;
};

struct DatasetFrame {
  std::string image;                 ///< path of the image file
  std::optional<FrameTruth> truth;   ///< absent when the layout has no ground truth
};

/// A frame that could not be loaded, and why; loading goes on with the others.
struct SkippedFrame {
  std::string what;  ///< e.g. "ground_truth.jsonl:12: field 'iTc' ..."
};

struct Dataset {
  std::string root;  ///< the folder it was read from
  DatasetInfo info;
  std::vector<DatasetFrame> frames;
  std::vector<SkippedFrame> skipped;
};

}  // namespace airground::datasets
