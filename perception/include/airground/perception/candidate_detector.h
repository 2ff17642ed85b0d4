#pragma once
// The robust marker-candidate pipeline of the reference paper (section III.A.3): knowing
// the side a = f·d/z a marker has in the image, find the dark square outlines of side
// close to a even when dark objects thinner than a module (a/b) touch the marker's white
// margin, the case where the classic ArUco pipeline (Garrido-Jurado et al. 2014) fails.
//
//   grey ─► thresholdDarkAdaptive ─► labelDarkComponents ─► selectComponentsOfMarkerSize
//        ─► (per component, in its own ROI) cleanComponentMask ─► extractOutlines
//        ─► approximateQuad ─► isMarkerQuad ─► MarkerCandidate
//
// One file per stage, each stage a public function so it can be tested and timed alone:
//   candidate_params.h      every knob, with its default
//   threshold_components.h  stages 1-3: threshold, connected components, size selection
//   component_mask.h        stage 4: a component alone, its holes, closing/opening
//   quad_fit.h              stages 5-6: outlines, quad fits, the marker-quad test
//   candidate_scales.h      a = f·d/z, the scales of a range, each scale's settings
//
// This file chains them in two phases, so that a decoder can run between them (the robust
// detector's candidates → decode → search what is left):
//   1. findCandidateComponents: once per image the threshold and the labelling, once per
//      marker-sized component its mask alone and its holes; a component whose outline
//      already is a marker quad (a clean marker) gives that quad, taken as it is.
//   2. searchCandidateComponents: the per-scale morphology and quad fits on the other
//      components, except those inside a marker the caller read from a clean quad
//      (markers do not nest: they are its code cells, or pieces of its border).
//   3. searchWithThinWalledHoles: the components of phase 2 that left holes open as
//      thin-walled and hold no marker the caller read, searched again with them filled
//      (nothing to do when the pipeline closes: holes are then judged per scale).
// detectCandidates runs phases 1 and 2 without a decoder.
//
// All functions are free of globals and allocate their own buffers, so they may run
// concurrently on different images.

#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/perception/candidate_debug.h"
#include "airground/perception/candidate_params.h"
#include "airground/perception/candidate_scales.h"
#include "airground/perception/component_mask.h"
#include "airground/perception/quad_fit.h"
#include "airground/perception/threshold_components.h"

namespace airground::perception {

/// A marker-sized dark component, ready for the search.
struct CandidateComponent {
  int label = 0;
  ComponentMask alone;  ///< the component alone, with the margin the closing needs
  /// Its outlines and holes (found only when the pipeline does not close; the holes are
  /// dropped when fill_holes is off).
  MaskHoles holes;
  /// Its outline already is a marker-sized quad (take_clean_quads_directly): taken as it is,
  /// and searched per scale only if that quad is not read.
  bool taken_as_is = false;
  /// That quad (near_image_border: it reads on refined corners or the component gives nothing).
  std::optional<MarkerCandidate> clean;
  /// The holes the search left open as thin-walled (dropThinWalledHoles), for phase 3.
  MaskHoles thin_walled;
};

/// Phase 1's output, what phase 2 searches.
struct CandidateComponents {
  std::vector<ScaleSettings> scales;  ///< empty: no scale fits the image, nothing to search
  DarkComponents components;
  std::vector<CandidateComponent> selected;  ///< largest bounding box first
  bool closes = false;                       ///< some scale has a closing
  cv::Size image_size;
  double min_border_distance_px = 0.0;
};

/// Phase 1 on a grey (CV_8U) image: stages 1-3 once, stage 4's isolation and holes once per
/// selected component, and the clean quads (see CandidateComponent). Larger components
/// come first, so that a marker is read before what lies inside it.
CandidateComponents findCandidateComponents(const cv::Mat& grey,
                                            const RobustCandidateParams& params,
                                            CandidateDebug* debug = nullptr);

/// Whether the component's outline lies inside one of the quads (corners in the searched
/// image's pixels). A component inside a marker is one of its code cells, or a piece of
/// its border that a threshold window narrower than the border left apart (a range's
/// smallest scale, for a large marker).
bool liesInsideAMarker(const CandidateComponent& component,
                       const std::vector<std::array<cv::Point2f, 4>>& markers);

/// Phase 2: the per-scale search (stages 4-6, scales in increasing order) on the components
/// of `found` whose clean quad is not one of `markers` (the clean quads the caller read) and
/// that lie inside none of them. A clean quad that does not read is searched like any other
/// component: a stroke joined to a marker's border may still outline a quad, larger than
/// the marker, which the opening removes. Returns quads in clockwise image order; an outline found at
/// several scales is returned once per scale (the decoder's caller removes duplicates).
/// The thin-walled holes of each searched component are dropped from `found`.
std::vector<MarkerCandidate> searchCandidateComponents(
    CandidateComponents& found, const std::vector<std::array<cv::Point2f, 4>>& markers,
    CandidateDebug* debug = nullptr);

/// Phase 3: the components phase 2 searched with thin-walled holes left open (see
/// RobustCandidateParams::min_hole_wall_modules) and that hold the centre of none of
/// `markers` (every marker the caller read, in the searched image's pixels), searched again
/// (stages 4-6, every scale) with those holes filled. The wall rule weighs a wall measured
/// in whole pixels against min_hole_wall_modules modules: once that is more than a pixel
/// (from a module of 2.5 px at the default 0.4) a code cell's one-pixel wall fails it as a
/// margin piece's does, and the only way to tell them apart is whether the filled mask
/// gives a quad that decodes. Nothing is retried when the pipeline closes (phase 2 then
/// judges the holes per scale and keeps none aside). Same contract as phase 2.
std::vector<MarkerCandidate> searchWithThinWalledHoles(
    CandidateComponents& found, const std::vector<std::array<cv::Point2f, 4>>& markers,
    CandidateDebug* debug = nullptr);

/// The whole pipeline on a grey (CV_8U) image, without a decoder: the clean quads, then
/// the search's candidates on every other component, each clean quad taken as read (the
/// components inside it are not searched).
std::vector<MarkerCandidate> detectCandidates(const cv::Mat& grey,
                                              const RobustCandidateParams& params);

}  // namespace airground::perception
