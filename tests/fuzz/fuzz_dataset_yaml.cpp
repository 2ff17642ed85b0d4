// Fuzz target: a dataset folder's dataset.yaml (docs/datasets.md), loaded as `airground
// dataset eval DIR` loads it, the rest of the folder valid.
#include <cstdint>
#include <string>

#include "airground/datasets/dataset_format.h"
#include "airground/datasets/dataset_loader.h"
#include "dataset_folder.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string dir = airground::fuzz::datasetFolderWith(
      airground::datasets::kDatasetYaml, std::string(reinterpret_cast<const char*>(data), size));
  airground::fuzz::expectOkOrOneLineError(airground::datasets::loadDataset(dir), "dataset.yaml");
  return 0;
}
