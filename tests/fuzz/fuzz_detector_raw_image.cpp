// Fuzz target: every detector on an arbitrary 8-bit grey image of arbitrary size. The first
// four bytes give the width and height (1 to 65536 each; the height is cut so that an image
// stays within 2^17 pixels: 1- to 3-pixel-high 40 000-pixel-wide images and every octave of
// a 362×362 one, each run a sixteenth of the pixels of the former 2^21 cap), the rest the
// pixels, repeated to fill the image. Larger images are the reliability cases' (F25: 320×2,
// 40000×8) and the probe's.
#include <cstdint>

#include "marker_detectors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static airground::fuzz::MarkerDetectors detectors;  // built once: libFuzzer calls this per input
  const auto image = airground::fuzz::rawImage(data, size, 4);
  if (image) detectors.detectAll(*image);
  return 0;
}
