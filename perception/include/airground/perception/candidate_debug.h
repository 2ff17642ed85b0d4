#pragma once
// What the size-aware candidate pipeline shows of one run when asked: the phases of
// candidate_detector.h fill a CandidateDebug when given one (a null pointer, the default,
// costs a test per stage and nothing else). Each stage's output, every quad the search
// fitted with what became of it, and the time each stage took; `airground detect --debug`
// draws it (detection_debug.h).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/perception/component_mask.h"
#include "airground/perception/threshold_components.h"

namespace airground::perception {

/// A quad (or an outline no quad fits) met by stages 5-6.
struct QuadRecord {
  /// Corners in the searched image's pixels, clockwise when a candidate; empty when no quad
  /// fits the outline.
  std::vector<cv::Point2f> corners;
  /// The outline, kept only when no quad fits it.
  std::vector<cv::Point> outline;
  int label = 0;          ///< its component
  double scale_px = 0.0;  ///< a of the scale (0 for a clean quad before its scale is known)
  bool clean = false;     ///< the component's outline taken as it is, without the search
  /// Empty for a candidate (handed to decoding); else why not: "no quad", isMarkerQuad's
  /// refusal (quadRejection), or "outline too long". A candidate near the image border is
  /// handed to decoding too: the border rule is judged on the refined corners.
  std::string rejected;
};

/// A cleaned component mask of stage 4, at the scale that computed it.
struct MaskRecord {
  int label = 0;
  double scale_px = 0.0;
  ComponentMask mask;  ///< after hole filling and the opening
};

struct CandidateDebug {
  cv::Mat dark;                    ///< stage 1: the dark pixels (255)
  DarkComponents components;       ///< stage 2
  std::vector<int> selected;       ///< stage 3: marker-sized labels, largest box first
  std::vector<double> scales_px;   ///< the scales a_k
  std::vector<int> inside_marker;  ///< labels not searched: inside a marker read (markers do not nest)
  std::vector<int> thin_walled_retried;  ///< labels searched again with their thin-walled holes filled
  std::vector<MaskRecord> masks;   ///< stage 4: each mask the per-scale search computed
  std::vector<QuadRecord> quads;   ///< stages 5-6, clean quads first

  /// Milliseconds per stage: 1 threshold, 2-3 labelling and size selection, 4 isolating the
  /// components, finding their holes and the clean quads, 4 the per-scale masks (holes'
  /// walls, filling, opening, outlines), 5-6 the per-scale quad fits.
  double threshold_ms = 0.0, components_ms = 0.0, isolate_ms = 0.0, masks_ms = 0.0,
         quads_ms = 0.0;
};

}  // namespace airground::perception
