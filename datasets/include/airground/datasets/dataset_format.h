#pragma once
// The airground dataset format, version 1 (docs/datasets.md): a folder with
//   dataset.yaml        format, version, camera, markers (dictionary, side), made_by, frames
//   camera.xml          the same camera as ViSP camera XML (for `airground detect --camera`)
//   images/NNNNNN.png   8-bit grey frames
//   ground_truth.jsonl  one JSON object per frame (truth_json.h), in frame order
// DatasetWriter writes it, readAirgroundDataset reads it; both go through the same field
// names and number formatting, so a write then a read gives back the same values exactly.

#include <fstream>
#include <memory>
#include <string>

#include <visp3/core/vpImage.h>

#include "airground/core/result.h"
#include "airground/datasets/dataset.h"

namespace airground::datasets {

inline constexpr const char* kDatasetYaml = "dataset.yaml";
inline constexpr const char* kGroundTruthFile = "ground_truth.jsonl";
inline constexpr const char* kImagesFolder = "images";

class DatasetWriter {
public:
  /// Prepares dir: fails if dir holds a dataset already or is a file or a folder that is not
  /// empty. The dataset is written into a hidden folder beside it (".NAME.partial-PID": its
  /// camera.xml, images and ground truth) that finish() renames to dir, so that a run killed
  /// or failed halfway never leaves a folder that looks like a dataset. A custom dictionary
  /// file (info.dictionary a path, not a predefined name) is copied into the dataset and
  /// recorded by its file name, in dataset.yaml and in each marker's truth, so that the
  /// dataset folder holds all it needs wherever it is read from.
  static Result<DatasetWriter> create(const std::string& dir, const DatasetInfo& info);

  /// Appends one frame: images/NNNNNN.png and its line of ground truth.
  Status add(const vpImage<unsigned char>& image, const FrameTruth& truth);

  /// Writes dataset.yaml with the frame count, then moves the dataset into place.
  Status finish();
  /// Removes what was written (a failed run leaves nothing).
  void abandon();

  std::size_t frames() const { return frames_; }

private:
  DatasetWriter(std::string dir, std::string staging, DatasetInfo info);
  std::string dir_;
  std::string staging_;  ///< the hidden folder written until finish()
  DatasetInfo info_;
  std::string dictionary_given_;  ///< a custom dictionary's path as given; empty otherwise
  std::unique_ptr<std::ofstream> truth_;
  std::size_t frames_ = 0;
};

/// Writes dataset.yaml (frames: the count to record).
Status writeDatasetYaml(const std::string& path, const DatasetInfo& info, std::size_t frames);

/// Reads an airground dataset. Errors that make the whole dataset unusable (no or malformed
/// dataset.yaml, wrong format version, unknown dictionary, a ground truth that is not a
/// regular file, a line count other than `frames:`, an image path that leads outside the
/// folder) fail; a missing image or a malformed ground-truth line skips that frame
/// (Dataset::skipped, naming file and line).
Result<Dataset> readAirgroundDataset(const std::string& dir);

/// Whether a dictionary name is one the datasets know (OpenCV's predefined ArUco ones and
/// AprilTag families such as "APRILTAG_36h11", "tag36h11", "36h11").
bool isKnownDictionary(const std::string& name);

/// The AprilTag family part of a dictionary name ("APRILTAG_36h11" → "36h11"); other names
/// are returned unchanged.
std::string aprilTagFamilyOf(const std::string& dictionary);

}  // namespace airground::datasets
