#pragma once
// A one-frame airground dataset folder for the dataset fuzz targets: each fuzzes one of its
// files (dataset.yaml or ground_truth.jsonl) and keeps the other files valid.

#include <string>

namespace airground::fuzz {

/// A valid dataset.yaml of one 32 × 24 frame (docs/datasets.md).
extern const char* const kValidDatasetYaml;
/// A valid ground-truth line for that frame.
extern const char* const kValidTruthLine;

/// The folder (made once per process, with its images/000000.png) whose `file` is then
/// overwritten with `content`; returns the folder.
std::string datasetFolderWith(const std::string& file, const std::string& content);

}  // namespace airground::fuzz
