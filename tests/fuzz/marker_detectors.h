#pragma once
// The four detectors of `airground detect --detector` (robust, opencv, aruco2014, apriltag)
// with pose estimation on, run in turn on one image by the detector fuzz targets, on the
// calling thread only (OpenCV's own threads off): one fuzzing job is one core.

#include <memory>
#include <vector>

#include <visp3/core/vpImage.h>

#include "airground/perception/marker_detector.h"

namespace airground::fuzz {

class MarkerDetectors {
public:
  MarkerDetectors();
  /// Every detector on `image`, poses estimated with a camera centred on it.
  void detectAll(const vpImage<unsigned char>& image);

private:
  std::vector<std::unique_ptr<perception::MarkerDetector>> detectors_;
};

}  // namespace airground::fuzz
