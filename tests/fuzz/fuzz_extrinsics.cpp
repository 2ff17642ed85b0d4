// Fuzz target: the camera-to-body extrinsics file (`live --extrinsics`, docs/calibration.md).
#include <cstdint>

#include "airground/calib/extrinsics_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = airground::fuzz::writeInputFile("extrinsics.yaml", data, size);
  airground::fuzz::expectOkOrOneLineError(airground::calib::readExtrinsicsFile(path), "extrinsics");
  return 0;
}
