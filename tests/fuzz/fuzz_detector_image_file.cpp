// Fuzz target: any bytes as an image file (PNG, JPEG, PGM, … whatever OpenCV decodes), read
// as `airground detect IMAGE` reads it, then every detector on what decodes.
#include <cstdint>

#include "airground/perception/image_file.h"
#include "fuzz_input.h"
#include "marker_detectors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static airground::fuzz::MarkerDetectors detectors;  // built once: libFuzzer calls this per input
  const std::string path = airground::fuzz::writeInputFile("image.img", data, size);
  auto image = airground::perception::readGreyImage(path);
  airground::fuzz::expectOkOrOneLineError(image, "image file");
  if (image) detectors.detectAll(*image);
  return 0;
}
