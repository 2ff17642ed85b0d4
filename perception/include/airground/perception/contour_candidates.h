#pragma once
// The classic ArUco candidate search (Garrido-Jurado et al., "Automatic generation and
// detection of highly reliable fiducial markers under occlusion", Pattern Recognition 2014),
// with the defaults of OpenCV 4.6's cv::aruco::DetectorParameters:
//
//   grey ─► adaptive threshold at windows 3, 13, 23 px (offset 7) ─► contours (all levels)
//        ─► perimeter within [0.03, 4]·max(width, height) ─► Douglas-Peucker at 3% of the
//        perimeter ─► convex quadrilateral, corners ≥ 5% of the perimeter apart and ≥ 3 px
//        from the image border ─► MarkerCandidate
//
// It takes any convex quad, at any size and any view, so it finds every marker whose dark
// border stands out as a quadrilateral outline in one of the thresholds: what the classic
// detector finds. The robust detector runs it first, then the paper's size-aware pipeline
// (candidate_detector.h) on what is left, for markers whose margin is touched.

#include <vector>

#include <opencv2/core.hpp>

#include "airground/perception/candidate_detector.h"

namespace airground::perception {

/// Every knob of the classic search, with OpenCV 4.6's defaults.
struct ContourCandidateParams {
  /// Adaptive-threshold windows: min, min + step, … ≤ max (adaptiveThreshWinSizeMin/Max/Step).
  int window_min_px = 3;
  int window_max_px = 23;
  int window_step_px = 10;
  /// A pixel is dark when it is this many grey levels below its window's mean
  /// (adaptiveThreshConstant).
  double threshold_offset = 7.0;
  /// Contour perimeter bounds, in fractions of the image's larger side
  /// (minMarkerPerimeterRate, maxMarkerPerimeterRate).
  double min_perimeter_rate = 0.03;
  double max_perimeter_rate = 4.0;
  /// Douglas-Peucker tolerance as a fraction of the perimeter (polygonalApproxAccuracyRate).
  double polygon_accuracy_rate = 0.03;
  /// Shortest side, as a fraction of the perimeter (minCornerDistanceRate).
  double min_corner_distance_rate = 0.05;
  /// Candidates with a corner closer than this to the image border are flagged
  /// MarkerCandidate::near_image_border (OpenCV drops them: minDistanceToBorder).
  double min_border_distance_px = 3.0;
  /// Candidates from different thresholds whose corners are, on average, closer than this
  /// fraction of the perimeter are one outline (minMarkerDistanceRate): kept once.
  double same_outline_rate = 0.05;
};

/// Adaptive-threshold windows the search runs at (odd, ≥ 3).
std::vector<int> contourThresholdWindows(const ContourCandidateParams& params);

/// Convex quadrilateral outlines of one binary image (255 dark), by the rules above.
std::vector<MarkerCandidate> quadOutlines(const cv::Mat& dark, cv::Size image_size,
                                          const ContourCandidateParams& params);

/// The whole search on a grey (CV_8U) image: candidates of every threshold, each outline
/// once (the largest perimeter first), corners clockwise in the image. side_px is the
/// candidate's mean side.
std::vector<MarkerCandidate> findContourCandidates(const cv::Mat& grey,
                                                   const ContourCandidateParams& params = {});

}  // namespace airground::perception
