// Fuzz target: the robust detector alone — the project's own detector, in both of its modes —
// on an arbitrary 8-bit grey image of arbitrary size. detector_raw_image runs it too, but
// beside the three baselines, and its corpus fills with images on which their libraries
// take seconds (OpenCV's detector 1.55 s on a 7-byte input that robust reads in 27 ms):
// its rate falls to a few executions a second. Here only the project's detector runs.
// Bytes 0–3 give the width and height as in detector_raw_image (1 to 65536 each, the height
// cut to keep the image within 2^17 pixels); byte 4 the mode: 0 the general mode (no size,
// detect(I)), k > 0 the paper mode with the expected side a = k/2 px (0.5 to 127.5 px, also
// sides larger than the image: detect(I, a)); the rest the pixels, repeated to fill the image.
#include <cstdint>
#include <optional>

#include "marker_detectors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static airground::fuzz::MarkerDetectors detectors({"robust"});  // built once
  const auto image = airground::fuzz::rawImage(data, size, 5);
  if (!image) return 0;
  std::optional<double> side_px;
  if (data[4] != 0) side_px = data[4] / 2.0;
  detectors.detectAll(*image, side_px);
  return 0;
}
