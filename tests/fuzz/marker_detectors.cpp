#include "marker_detectors.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <opencv2/core/utility.hpp>

#include "airground/perception/camera_model.h"
#include "airground/perception/marker_detector_factory.h"

namespace airground::fuzz {

std::optional<vpImage<unsigned char>> rawImage(const std::uint8_t* data, std::size_t size, std::size_t pixels_from) {
  if (size < std::max<std::size_t>(4, pixels_from)) return std::nullopt;
  const unsigned width = 1u + (data[0] | (unsigned{data[1]} << 8));
  const unsigned max_height = std::max(1u, (1u << 17) / width);
  const unsigned height = std::min(1u + (data[2] | (unsigned{data[3]} << 8)), max_height);
  vpImage<unsigned char> image(height, width, 0);
  const std::size_t n = size - pixels_from;
  if (n > 0)
    for (unsigned i = 0; i < image.getSize(); ++i) image.bitmap[i] = data[pixels_from + i % n];
  return image;
}

MarkerDetectors::MarkerDetectors(std::vector<std::string> names) {
  // OpenCV's parallel loops would spread each input over every core and make a run's speed
  // depend on the machine's load (118 → 167 executions/s for detector_raw_image, 60 s).
  cv::setNumThreads(0);
  for (const std::string& name : names) {
    perception::DetectorChoice choice;  // default dictionary, no size: the general mode
    choice.detector = name;
    auto detector = perception::makeMarkerDetector(choice);
    if (!detector) {
      std::fprintf(stderr, "fuzz: detector %s: %s\n", name.c_str(), detector.error().message.c_str());
      std::abort();
    }
    detectors_.push_back(std::move(*detector));
  }
}

void MarkerDetectors::detectAll(const vpImage<unsigned char>& image, std::optional<double> expected_side_px) {
  const double w = image.getWidth(), h = image.getHeight();
  const auto camera = perception::pinholeCamera(w, w, (w - 1) / 2, (h - 1) / 2, image.getWidth(), image.getHeight());
  for (auto& detector : detectors_) {
    detector->setPoseEstimation(camera, 0.1);
    detector->detect(image, expected_side_px);
  }
}

}  // namespace airground::fuzz
