// Fuzz target: a dataset folder's ground_truth.jsonl (JSON lines, docs/datasets.md), loaded
// as `airground dataset eval DIR` loads it, the rest of the folder valid. Every frame
// skipped must say why on one line too.
#include <cstdint>
#include <string>

#include "airground/datasets/dataset_format.h"
#include "airground/datasets/dataset_loader.h"
#include "dataset_folder.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string dir = airground::fuzz::datasetFolderWith(
      airground::datasets::kGroundTruthFile, std::string(reinterpret_cast<const char*>(data), size));
  auto dataset = airground::datasets::loadDataset(dir);
  airground::fuzz::expectOkOrOneLineError(dataset, "ground truth");
  if (dataset)
    for (const auto& skipped : dataset->skipped)
      airground::fuzz::expectOneLineError(airground::Error{skipped.what}, "ground truth (skipped frame)");
  return 0;
}
