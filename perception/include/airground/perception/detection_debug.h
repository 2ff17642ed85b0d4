#pragma once
// What RobustMarkerDetector::detectOnGrey shows of one run when given a RobustDetectionDebug:
// the classic contour pass's candidates, per octave the size-aware pass's stages
// (candidate_debug.h), every candidate handed to decoding with what became of it, and the
// time of each stage. Null, the default, the detector records nothing and costs a test per
// stage. `airground detect --debug DIR` draws it (perception/cli/detect_debug.h).

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/perception/candidate_debug.h"
#include "airground/perception/candidate_params.h"
#include "airground/perception/marker_detection.h"
#include "airground/perception/quad_fit.h"

namespace airground::perception {

/// One candidate of the decoding phase.
struct DecodeRecord {
  std::array<cv::Point2f, 4> corners;  ///< the candidate's, full-resolution pixels
  /// Which pass found it: "contour" (the classic pass), "clean" (a clean quad of the
  /// size-aware pass, read before the search), "search" (the size-aware pass's search).
  std::string pass;
  int octave = -1;  ///< index in RobustDetectionDebug::octaves; -1 for the contour pass
  /// "decoded", "did not decode", "inside a marker read" (not decoded: markers do not
  /// nest), "outline already read" (the same outline at another scale or pass), "did not
  /// decode before" (the same quad again) or "near the image border, not refined" (a
  /// corner within RobustCandidateParams::min_border_distance_px of the border, and the
  /// refiner did not measure all four sides inside the image).
  std::string outcome;
  int id = -1;          ///< when decoded
  int bit_errors = -1;  ///< when decoded
};

/// One octave of the size-aware pass.
struct OctaveDebug {
  int factor = 1;             ///< the searched image is the input reduced this many times
  MarkerSideRange sides_px;   ///< sides searched, full-resolution pixels
  cv::Mat grey;               ///< the searched image
  CandidateDebug candidates;  ///< its stages, in the searched image's pixels
  double pyramid_ms = 0.0;    ///< reducing the image (cv::pyrDown)
  double decode_clean_ms = 0.0;  ///< refining and decoding the clean quads
  double decode_ms = 0.0;        ///< refining and decoding the search's candidates
};

struct RobustDetectionDebug {
  std::vector<MarkerCandidate> contour_candidates;  ///< the classic pass's, largest first
  double contour_ms = 0.0;         ///< the classic pass's thresholds and outlines
  double contour_decode_ms = 0.0;  ///< refining and decoding its candidates
  std::vector<OctaveDebug> octaves;
  std::vector<DecodeRecord> decodes;        ///< in the order they were considered
  double duplicates_ms = 0.0;               ///< keeping one detection per marker
  double total_ms = 0.0;                    ///< the whole detectOnGrey call
  std::vector<MarkerDetection> detections;  ///< what detectOnGrey returned
};

}  // namespace airground::perception
