#pragma once
// The detectors of `airground detect --detector` (robust, opencv, aruco2014, apriltag) with
// pose estimation on, run in turn on one image by the detector fuzz targets, on the calling
// thread only (OpenCV's own threads off): one fuzzing job is one core.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpImage.h>

#include "airground/perception/marker_detector.h"
#include "airground/perception/marker_detector_factory.h"

namespace airground::fuzz {

/// The raw-image targets' image: bytes 0–3 give the width and height (1 + a little-endian
/// 16-bit value each, 1 to 65536; the height cut so that the image stays within 2^17
/// pixels), the bytes from `pixels_from` on the pixels, repeated to fill the image (black
/// when there are none). nullopt when the input is shorter than `pixels_from`.
std::optional<vpImage<unsigned char>> rawImage(const std::uint8_t* data, std::size_t size, std::size_t pixels_from);

class MarkerDetectors {
public:
  /// The detectors named in `names`; by default all four.
  explicit MarkerDetectors(std::vector<std::string> names = perception::detectorNames());
  /// Every detector on `image`, poses estimated with a camera centred on it; with
  /// `expected_side_px`, detect(I, side): the robust detector's paper mode.
  void detectAll(const vpImage<unsigned char>& image, std::optional<double> expected_side_px = std::nullopt);

private:
  std::vector<std::unique_ptr<perception::MarkerDetector>> detectors_;
};

}  // namespace airground::fuzz
