#include "airground/perception/marker_detector_factory.h"

#include <utility>

#include "airground/perception/apriltag_detector.h"
#include "airground/perception/marker_dictionary.h"
#include "airground/perception/opencv_aruco_detector.h"
#include "airground/perception/robust_marker_detector.h"

namespace airground::perception {

Result<std::unique_ptr<MarkerDetector>> makeMarkerDetector(const DetectorChoice& choice) {
  if (choice.detector == "apriltag") {
    std::string family = choice.dictionary.empty() ? "36h11" : choice.dictionary;
    for (const char* prefix : {"DICT_APRILTAG_", "APRILTAG_"}) {
      if (family.rfind(prefix, 0) == 0) family = family.substr(std::string(prefix).size());
    }
    const auto f = aprilTagFamily(family);
    if (!f) return f.error();
    return std::unique_ptr<MarkerDetector>(std::make_unique<AprilTagMarkerDetector>(*f));
  }
  if (choice.detector != "robust" && choice.detector != "opencv" && choice.detector != "aruco2014")
    return makeError("unknown detector '" + choice.detector + "' (expected " + kDetectorNamesText + ")");
  const auto dictionary =
      loadDictionary(choice.dictionary.empty() ? std::string("4X4_50") : choice.dictionary);
  if (!dictionary) return dictionary.error();
  if (choice.detector == "opencv")
    return std::unique_ptr<MarkerDetector>(std::make_unique<OpenCvArucoDetector>(*dictionary));
  if (choice.detector == "aruco2014")
    return std::unique_ptr<MarkerDetector>(std::make_unique<OpenCvArucoDetector>(*dictionary, aruco2014Parameters()));
  RobustMarkerDetectorParams params;
  params.dictionary = *dictionary;
  // A known side a = f·d/z is the one-scale range [a, a]; otherwise the default range.
  if (choice.expected_side_px) {
    params.side_range_px = {*choice.expected_side_px, *choice.expected_side_px};
  }
  auto robust = RobustMarkerDetector::create(std::move(params));
  if (!robust) return robust.error();
  return std::unique_ptr<MarkerDetector>(
      std::make_unique<RobustMarkerDetector>(std::move(*robust)));
}

}  // namespace airground::perception
