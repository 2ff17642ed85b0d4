// Fuzz target: the pose-pairs file of `airground calib extrinsics --pairs` (docs/calibration.md).
#include <cstdint>

#include "airground/calib/pose_pairs_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = airground::fuzz::writeInputFile("pairs.yaml", data, size);
  airground::fuzz::expectOkOrOneLineError(airground::calib::readPosePairsFile(path), "pose pairs");
  return 0;
}
