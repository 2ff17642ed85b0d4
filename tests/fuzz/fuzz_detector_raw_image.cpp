// Fuzz target: every detector on an arbitrary 8-bit grey image of arbitrary size. The first
// four bytes give the width and height (1 to 65536 each; the height is cut so that an image
// stays within 2^17 pixels: 1- to 3-pixel-high 40 000-pixel-wide images and every octave of
// a 362×362 one, each run a sixteenth of the pixels of the former 2^21 cap), the rest the
// pixels, repeated to fill the image. Larger images are the reliability cases' (F25: 320×2,
// 40000×8) and the probe's.
#include <algorithm>
#include <cstdint>

#include <visp3/core/vpImage.h>

#include "marker_detectors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static airground::fuzz::MarkerDetectors detectors;  // built once: libFuzzer calls this per input
  if (size < 4) return 0;
  const unsigned width = 1u + (data[0] | (unsigned{data[1]} << 8));
  const unsigned max_height = std::max(1u, (1u << 17) / width);
  const unsigned height = std::min(1u + (data[2] | (unsigned{data[3]} << 8)), max_height);
  vpImage<unsigned char> image(height, width, 0);
  const std::size_t n = size - 4;
  if (n > 0)
    for (unsigned i = 0; i < image.getSize(); ++i) image.bitmap[i] = data[4 + i % n];
  detectors.detectAll(image);
  return 0;
}
