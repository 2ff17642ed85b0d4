// Fuzz target: a camera file named *.xml (ViSP camera XML unless the content says OpenCV),
// read as `airground detect --camera` reads it.
#include <cstdint>

#include "airground/perception/camera_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = airground::fuzz::writeInputFile("camera.xml", data, size);
  airground::fuzz::expectOkOrOneLineError(airground::perception::readCameraFile(path), "camera xml");
  return 0;
}
