#pragma once
// The robust ArUco detector of the reference paper (section III.A.3): the size-aware
// candidate pipeline (candidate_detector.h), sub-pixel corners from the outer edges
// (corner_refiner.h) and decoding against an ArUco dictionary (marker_decoder.h).
//
// Use it like vpDetectorAprilTag:
//   RobustMarkerDetectorParams p;
//   p.dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
//   p.marker_side_m = 0.10; p.focal_px = 256; p.altitude_m = 1.2;
//   RobustMarkerDetector detector(p);
//   if (detector.detect(I)) for (const auto& d : detector.detections()) ... d.id, d.corners
//
// Construction only stores the parameters; detect() keeps no state between calls other
// than the last detections, and detectOnGrey() is const and may run concurrently.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>

#include "airground/core/result.h"
#include "airground/perception/candidate_detector.h"
#include "airground/perception/corner_refiner.h"
#include "airground/perception/marker_decoder.h"
#include "airground/perception/marker_detector.h"

namespace airground::perception {

/// Everything the robust detector needs, with its defaults.
struct RobustMarkerDetectorParams {
  /// The ArUco dictionary to decode (predefined or custom). b = markerSize + 2·border_bits.
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  /// Side d of the marker's black square, in metres.
  double marker_side_m = 0.10;
  /// Focal length f in pixels.
  double focal_px = 256.0;
  /// Camera altitude z above the ground, in metres; when set, a = f·d/z (paper, III.A.3).
  std::optional<double> altitude_m;
  /// Used when altitude_m is not set: the range of marker sides searched, in pixels.
  MarkerSideRange side_range_px{12.0, 120.0};

  /// The candidate pipeline's knobs; its side_px and marker_bits are set from the fields
  /// above and the dictionary.
  RobustCandidateParams candidates;
  MarkerDecoderParams decoder;
  CornerRefinerParams refiner;
  /// A candidate whose centre and mean side are both within this fraction of the side of
  /// an outline already decoded is that outline found at another scale: it is skipped
  /// (refining and decoding it again would cost as much and read the same marker).
  double same_outline_fraction = 0.1;
  /// Two detections of one id whose centres are closer than this fraction of their side
  /// are one marker (its outline found at two scales): the one with fewer bit errors stays.
  double duplicate_distance_fraction = 0.5;
};

/// Checks the parameters a user sets (dictionary, sizes, altitude, range); the error names
/// the field.
Status validate(const RobustMarkerDetectorParams& params);

/// The side range a detector with these parameters searches: [a, a] for a known altitude.
MarkerSideRange searchedSideRange(const RobustMarkerDetectorParams& params);

class RobustMarkerDetector : public MarkerDetector {
public:
  /// Parameters must pass validate(); create() checks them for you.
  explicit RobustMarkerDetector(RobustMarkerDetectorParams params);
  static Result<RobustMarkerDetector> create(RobustMarkerDetectorParams params);

  const RobustMarkerDetectorParams& params() const { return params_; }

  /// The detector on an OpenCV grey image (CV_8U): corners in OpenCV's order, refined.
  std::vector<MarkerDetection> detectOnGrey(const cv::Mat& grey) const;

protected:
  std::vector<MarkerDetection> detectMarkers(const vpImage<unsigned char>& I) override;

private:
  RobustMarkerDetectorParams params_;
  RobustCandidateParams candidate_params_;  // with side_px and marker_bits filled in
};

}  // namespace airground::perception
