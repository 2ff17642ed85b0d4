// Fuzz target: a camera file named *.yaml (OpenCV FileStorage YAML), read as `airground
// detect --camera` reads it.
#include <cstdint>

#include "airground/perception/camera_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = airground::fuzz::writeInputFile("camera.yaml", data, size);
  airground::fuzz::expectOkOrOneLineError(airground::perception::readCameraFile(path), "camera yaml");
  return 0;
}
