#pragma once
// Builds any of this project's detectors by name, the way `airground detect --detector`,
// the benchmarks and the mission choose one.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "airground/core/result.h"
#include "airground/perception/marker_detector.h"

namespace airground::perception {

struct DetectorChoice {
  /// "robust" (the paper's pipeline), "opencv" (cv::aruco baseline, OpenCV's defaults),
  /// "aruco2014" (cv::aruco as the paper's [9] ran: aruco2014Parameters()) or "apriltag" (ViSP).
  std::string detector = "robust";
  /// ArUco dictionary name or file (marker_dictionary.h); for "apriltag", the family
  /// ("36h11", also "APRILTAG_36h11"); empty: 4X4_50, or 36h11 for "apriltag".
  std::string dictionary;
  /// Expected marker side a = f·d/z in pixels (paper, section III.A.3), when known; the
  /// robust detector searches a range of sides otherwise.
  std::optional<double> expected_side_px;
};

/// The detectors `makeMarkerDetector` knows, for help texts.
inline constexpr const char* kDetectorNames[] = {"robust", "opencv", "aruco2014", "apriltag"};
/// The names as a help or error text: "robust, opencv, aruco2014 or apriltag".
inline constexpr const char* kDetectorNamesText = "robust, opencv, aruco2014 or apriltag";
/// kDetectorNames as strings (e.g. for CLI11's IsMember).
inline std::vector<std::string> detectorNames() { return {std::begin(kDetectorNames), std::end(kDetectorNames)}; }

Result<std::unique_ptr<MarkerDetector>> makeMarkerDetector(const DetectorChoice& choice);

}  // namespace airground::perception
