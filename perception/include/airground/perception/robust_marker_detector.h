#pragma once
// The robust ArUco detector of the reference paper (section III.A.3): the size-aware
// candidate pipeline (candidate_detector.h), sub-pixel corners from the outer edges
// (corner_refiner.h) and decoding against an ArUco dictionary (marker_decoder.h).
//
// It finds every marker the classic pipeline finds and more: the classic contour pass
// (contour_candidates.h: every convex quad outline, any size, any view) runs first, then the
// paper's size-aware morphology on the components no marker was read from, for the markers
// whose white margin a dark object touches. Each physical outline is decoded once.
//
// Use it like vpDetectorAprilTag:
//   RobustMarkerDetectorParams p;
//   p.dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
//   p.marker_side_m = 0.10; p.focal_px = 256; p.altitude_m = 1.2;
//   RobustMarkerDetector detector(p);
//   if (detector.detect(I)) for (const auto& d : detector.detections()) ... d.id, d.corners
//   detector.detect(I, a);  // this frame's a = f·d/z, when the altitude moves (nothing rebuilt)
//   detector.detect(I, MarkerSideRange{lo, hi});  // or this frame's range of sides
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
#include "airground/perception/contour_candidates.h"
#include "airground/perception/corner_refiner.h"
#include "airground/perception/marker_decoder.h"
#include "airground/perception/marker_detector.h"

namespace airground::perception {

struct RobustDetectionDebug;  // detection_debug.h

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
  /// Used when altitude_m is not set: the range of marker sides the size-aware pass
  /// searches, in pixels (from kSmallestSearchedSidePx when it reaches above it). Unset, it
  /// follows each image (imageSideRange).
  std::optional<MarkerSideRange> side_range_px;

  /// Run the classic contour pass before the size-aware one (see the header comment). With
  /// the side a known (the paper's downward camera, `--altitude`, `--marker-px`) it keeps,
  /// of the outlines at the classic pipeline's thresholds (`contours`), those whose
  /// perimeter lies within known_size_perimeter_range of 4a: a tilted view
  /// or an altitude error puts a clean marker outside the size-aware pass's side window
  /// (on the strokes preset, 25° of tilt: 81% of clean markers read without it).
  bool contour_pass = true;
  MarkerSideRange known_size_perimeter_range{0.5, 1.6};
  ContourCandidateParams contours;

  /// A range of sides is searched in octaves (searchOctaves), the last of which may span
  /// up to this ratio rather than leave a short one.
  double octave_ratio = 3.0;

  /// The candidate pipeline's knobs; its side_px and marker_bits are set from the fields
  /// above and the dictionary.
  RobustCandidateParams candidates;
  MarkerDecoderParams decoder;
  CornerRefinerParams refiner;
  /// The refiner's search along each side's normal reaches at most this many modules
  /// (side / b) from the candidate's edge, whatever refiner.search_half_width_fraction says:
  /// past a marker's white margin (often one module) it meets the floor's edges, which on
  /// ViSP's 1920×1080 benchmark pulled a corner 30 px away at 1.6 modules.
  double refiner_search_max_modules = 1.0;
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

/// The smallest marker side searched, in pixels, unless a single side or a range wholly
/// below it is asked for: a 6-bit marker under 10 px has modules under 1.7 px, which blur
/// and pixel sampling leave unreadable.
inline constexpr double kSmallestSearchedSidePx = 10.0;

/// Marker sides searched in an image of this size when nothing tells the size: from
/// max(10 px, OpenCV's smallest perimeter, 3% of the larger side, over 4) to the smaller
/// side of the image.
MarkerSideRange imageSideRange(cv::Size image_size);

/// The side range a detector with these parameters searches in an image of this size:
/// the sides given with the image (finite, 0 < min <= max), else [a, a] for a known
/// altitude, side_range_px when set, else imageSideRange(image_size). A range (given with
/// the image, or side_range_px) that reaches above kSmallestSearchedSidePx starts there.
MarkerSideRange searchedSideRange(const RobustMarkerDetectorParams& params, cv::Size image_size,
                                  std::optional<MarkerSideRange> expected_sides_px = std::nullopt);

/// One octave of a searched range: sides [min, max] in full-resolution pixels, searched on
/// the image reduced `factor` times (a power of two, by cv::pyrDown).
struct SearchOctave {
  MarkerSideRange sides;
  int factor = 1;
};

/// The octaves of a range: [lo, 2lo] on the full image, [2lo, 4lo] on the image halved, …,
/// the last up to octave_ratio·lo so that none is shorter than an octave. One octave for a
/// single side (a known altitude), at full resolution.
std::vector<SearchOctave> searchOctaves(const MarkerSideRange& sides, double octave_ratio);

class RobustMarkerDetector : public MarkerDetector {
public:
  /// Parameters must pass validate(); create() checks them for you.
  explicit RobustMarkerDetector(RobustMarkerDetectorParams params);
  static Result<RobustMarkerDetector> create(RobustMarkerDetectorParams params);

  const RobustMarkerDetectorParams& params() const { return params_; }

  /// The detector on an OpenCV grey image (CV_8U): corners in OpenCV's order, refined.
  /// With `debug`, each stage's output and time are recorded there (detection_debug.h);
  /// null, the default, records nothing. Sides given with the image ([a, a] for this
  /// frame's a = f·d/z; see searchedSideRange) are searched instead of the parameters'
  /// altitude or range, at no cost: a moving altitude needs no new detector, and the result
  /// is that of a detector built for them.
  std::vector<MarkerDetection> detectOnGrey(const cv::Mat& grey, RobustDetectionDebug* debug = nullptr,
                                            std::optional<MarkerSideRange> expected_sides_px = std::nullopt) const;

protected:
  std::vector<MarkerDetection> detectMarkers(const vpImage<unsigned char>& I) override;
  std::vector<MarkerDetection> detectMarkersOfSides(const vpImage<unsigned char>& I,
                                                    const MarkerSideRange& expected_sides_px) override;

private:
  RobustMarkerDetectorParams params_;
  RobustCandidateParams candidate_params_;  // with marker_bits filled in
  CornerRefinerParams refiner_params_;      // with the search capped in modules
};

}  // namespace airground::perception
