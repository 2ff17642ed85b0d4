#include "airground/perception/robust_marker_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "airground/perception/detection_debug.h"
#include "airground/perception/quad_fit.h"

namespace airground::perception {

Status validate(const RobustMarkerDetectorParams& params) {
  if (params.dictionary.empty() || params.dictionary->markerSize <= 0) {
    return makeError("robust detector: no dictionary given");
  }
  if (params.decoder.border_bits < 1) {
    return makeError("robust detector: border_bits must be at least 1");
  }
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (params.altitude_m) {
    if (!positive(*params.altitude_m)) return makeError("robust detector: altitude must be > 0 m and finite");
    if (!positive(params.marker_side_m)) {
      return makeError("robust detector: marker size must be > 0 m and finite");
    }
    if (!positive(params.focal_px)) return makeError("robust detector: focal length must be > 0 px and finite");
  } else if (params.side_range_px &&
             (!positive(params.side_range_px->min_px) || !positive(params.side_range_px->max_px) ||
              !(params.side_range_px->max_px >= params.side_range_px->min_px))) {
    return makeError("robust detector: marker side range must satisfy 0 < min <= max pixels, finite");
  }
  const double t = params.candidates.side_tolerance;
  if (!(t > 0.0 && t < 1.0)) return makeError("robust detector: side_tolerance must be in (0, 1)");
  return okStatus();
}

MarkerSideRange imageSideRange(cv::Size image_size) {
  const double larger = std::max(image_size.width, image_size.height);
  const double smaller = std::min(image_size.width, image_size.height);
  const double min_px = std::max(kSmallestSearchedSidePx, ContourCandidateParams{}.min_perimeter_rate * larger / 4.0);
  return {min_px, std::max(min_px, smaller)};
}

namespace {

// A range that reaches above the smallest side searched starts there: markers under it
// do not read (kSmallestSearchedSidePx), and an octave spent on them would put the
// markers just above on the image halved, too small there to read (strokes preset, 400 frames, seed 1, frame 177: the floor in view gave
// [5.3, 23.3] px, searched as [5.3, 10.6] at full resolution and [10.6, 23.3] halved, which
// lost a stroked marker of 10.5 px). A range wholly below it is searched as given.
MarkerSideRange fromSmallestSearched(MarkerSideRange range) {
  if (range.min_px < kSmallestSearchedSidePx && range.max_px > kSmallestSearchedSidePx) {
    range.min_px = kSmallestSearchedSidePx;
  }
  return range;
}

}  // namespace

MarkerSideRange searchedSideRange(const RobustMarkerDetectorParams& params, cv::Size image_size,
                                  std::optional<MarkerSideRange> expected_sides_px) {
  if (expected_sides_px && std::isfinite(expected_sides_px->max_px) && expected_sides_px->min_px > 0.0 &&
      expected_sides_px->max_px >= expected_sides_px->min_px)
    return fromSmallestSearched(*expected_sides_px);
  if (params.altitude_m) {
    const double a = expectedMarkerSidePx(params.focal_px, params.marker_side_m, *params.altitude_m);
    return {a, a};
  }
  if (params.side_range_px) return fromSmallestSearched(*params.side_range_px);
  return imageSideRange(image_size);
}

std::vector<SearchOctave> searchOctaves(const MarkerSideRange& sides, double octave_ratio) {
  if (!(sides.max_px > sides.min_px) || !(octave_ratio >= 2.0)) return {{sides, 1}};
  std::vector<SearchOctave> octaves;
  int factor = 1;
  for (double lo = sides.min_px; lo < sides.max_px; lo *= 2.0, factor *= 2) {
    // The last octave runs to the range's end when what would be left is short.
    const double hi = lo * octave_ratio >= sides.max_px ? sides.max_px : lo * 2.0;
    octaves.push_back({{lo, hi}, factor});
    if (hi >= sides.max_px) break;
  }
  return octaves;
}

RobustMarkerDetector::RobustMarkerDetector(RobustMarkerDetectorParams params)
    : params_(std::move(params)), candidate_params_(params_.candidates) {
  candidate_params_.marker_bits = params_.dictionary->markerSize + 2 * params_.decoder.border_bits;
  refiner_params_ = params_.refiner;
  refiner_params_.search_half_width_fraction =
      std::min(refiner_params_.search_half_width_fraction,
               params_.refiner_search_max_modules / candidate_params_.marker_bits);
}

Result<RobustMarkerDetector> RobustMarkerDetector::create(RobustMarkerDetectorParams params) {
  const Status status = validate(params);
  if (!status) return status.error();
  return RobustMarkerDetector(std::move(params));
}

namespace {

cv::Point2f centre(const std::array<cv::Point2f, 4>& corners) {
  return 0.25f * (corners[0] + corners[1] + corners[2] + corners[3]);
}

}  // namespace

std::vector<MarkerDetection> RobustMarkerDetector::detectOnGrey(const cv::Mat& grey,
                                                                RobustDetectionDebug* debug,
                                                                std::optional<MarkerSideRange> expected_sides_px) const {
  using Clock = std::chrono::steady_clock;
  auto msSince = [](Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  Clock::time_point call_start, start;
  if (debug) *debug = {}, call_start = start = Clock::now();
  struct Found {
    DecodedMarker marker;
    double side_px;
    std::array<float, 4> confidence;  ///< per corner of marker.corners
    bool refined;                     ///< read on the refiner's corners, not the candidate's
  };
  std::vector<Found> found;
  // Outlines already read on refined corners (centre, side): the same outline found at
  // another scale is not refined and decoded again. One read on a candidate's own corners
  // (its refinement failed) is not counted: another candidate of the marker may refine.
  std::vector<std::pair<cv::Point2f, double>> read;
  auto alreadyRead = [&](const cv::Point2f& c, double side) {
    return std::any_of(read.begin(), read.end(), [&](const auto& r) {
      return cv::norm(c - r.first) < params_.same_outline_fraction * std::min(side, r.second) &&
             std::abs(side - r.second) < params_.same_outline_fraction * std::min(side, r.second);
    });
  };
  // Candidates that did not decode, kept so that a quad met again is not decoded again.
  std::vector<std::array<cv::Point2f, 4>> unread;
  enum class Read { kDecoded, kOutlineAlreadyRead, kFailedBefore, kNotDecoded, kAtImageBorder };
  // Refines and decodes a candidate, once per outline.
  auto refineAndDecode = [&](const MarkerCandidate& candidate) {
    const cv::Point2f c = centre(candidate.corners);
    const double side = quadMeanSide(candidate.corners);
    if (alreadyRead(c, side)) return Read::kOutlineAlreadyRead;
    if (std::find(unread.begin(), unread.end(), candidate.corners) != unread.end()) return Read::kFailedBefore;
    // Most candidates near the image border are dark regions the border cuts, which do not
    // decode: one that does not on its own corners is not refined. Refining them all made
    // the detector 10% slower on the live test video's 1 800 frames (docs/live.md; mean
    // 8.3 ms against 7.6 per frame, side known); with this gate its time is unchanged and
    // it reads the same markers there.
    if (candidate.near_image_border &&
        !decodeMarker(grey, candidate.corners, *params_.dictionary, params_.decoder)) {
      unread.push_back(candidate.corners);
      return Read::kNotDecoded;
    }
    // Refine before decoding: the refined outline samples the cells better than the
    // candidate's, whose corners the opening rounded off.
    const std::optional<RefinedCorners> refined = refineMarkerCorners(grey, candidate.corners, refiner_params_);
    // Stage 6's border rule, on measured corners: a candidate near the image border is a
    // marker only where the refiner found all four of its edges and put every corner inside
    // the image (its pixel area). The outline of a marker the border cuts runs along the
    // border, where the refiner finds no edge.
    if (candidate.near_image_border &&
        (!refined || !insideImageBorder(refined->corners, grey.size(), -0.5))) {
      unread.push_back(candidate.corners);
      return Read::kAtImageBorder;
    }
    std::optional<DecodedMarker> marker = decodeMarker(
        grey, refined ? refined->corners : candidate.corners, *params_.dictionary, params_.decoder);
    std::array<float, 4> confidence{};  // 0: the candidate's own corners
    const bool on_refined = marker && refined;
    if (on_refined) confidence = refined->confidence;
    // A refinement that locked onto something beside an edge (a line drawn along it, a
    // shadow) samples the cells askew: the candidate's own corners may still read.
    if (!marker && refined && !candidate.near_image_border) {
      marker = decodeMarker(grey, candidate.corners, *params_.dictionary, params_.decoder);
    }
    if (!marker) {
      unread.push_back(candidate.corners);
      return Read::kNotDecoded;
    }
    std::array<float, 4> in_marker_order;  // as decodeMarker turns the corners
    for (int i = 0; i < 4; ++i) in_marker_order[i] = confidence[(i + 4 - marker->rotation) % 4];
    found.push_back({*marker, candidate.side_px, in_marker_order, on_refined});
    if (on_refined) read.emplace_back(c, side);
    return Read::kDecoded;
  };
  // The decoding phase's entry: true when the candidate is a marker (read now or before).
  auto readCandidate = [&](const MarkerCandidate& candidate, const char* pass, int octave) {
    const Read outcome = refineAndDecode(candidate);
    if (debug) {
      static constexpr const char* kOutcome[] = {"decoded", "outline already read", "did not decode before",
                                                 "did not decode", "near the image border, not refined"};
      DecodeRecord record{candidate.corners, pass, octave, kOutcome[static_cast<int>(outcome)]};
      if (outcome == Read::kDecoded) record.id = found.back().marker.id, record.bit_errors = found.back().marker.bit_errors;
      debug->decodes.push_back(std::move(record));
    }
    return outcome == Read::kDecoded || outcome == Read::kOutlineAlreadyRead;
  };
  auto skipped = [&](const MarkerCandidate& candidate, const char* pass, int octave) {
    if (debug) debug->decodes.push_back({candidate.corners, pass, octave, "inside a marker read"});
  };
  // Markers do not nest: a candidate whose centre lies inside a marker already read is one
  // of its code cells or the inside of its border. Inside a read on unrefined corners, only
  // a candidate of about the read's side is decoded (another outline of that marker, which
  // may refine); a smaller one is still a cell.
  auto insideARead = [&](const MarkerCandidate& candidate) {
    const cv::Point2f c = centre(candidate.corners);
    const double side = quadMeanSide(candidate.corners);
    return std::any_of(found.begin(), found.end(), [&](const Found& f) {
      const std::vector<cv::Point2f> quad(f.marker.corners.begin(), f.marker.corners.end());
      if (!(cv::pointPolygonTest(quad, c, false) > 0.0)) return false;
      return f.refined || side < (1.0 - params_.same_outline_fraction) * quadMeanSide(f.marker.corners);
    });
  };
  // 1. The classic pass: every quad outline of the classic pipeline, largest first.
  RobustCandidateParams candidate_params = candidate_params_;
  candidate_params.side_px = searchedSideRange(params_, grey.size(), expected_sides_px);
  const bool size_known = candidate_params.side_px.min_px == candidate_params.side_px.max_px;
  if (params_.contour_pass) {
    ContourCandidateParams contours = params_.contours;
    if (size_known) {
      // The classic pipeline's own thresholds (its three windows), only the outlines of
      // about the known side: a single window of the size-aware pass's size loses, where the
      // contrast is low, markers those thresholds find (`paper` frames with the contrast cut
      // to a tenth, side known: 429 of 633 clean markers read against OpenCV's 600; 629 with
      // the three windows, and every marker OpenCV reads).
      const double a = candidate_params.side_px.min_px;
      const double larger = std::max(grey.cols, grey.rows);
      contours.min_perimeter_rate = params_.known_size_perimeter_range.min_px * 4.0 * a / larger;
      contours.max_perimeter_rate = params_.known_size_perimeter_range.max_px * 4.0 * a / larger;
    }
    const std::vector<MarkerCandidate> candidates = findContourCandidates(grey, contours);
    if (debug) debug->contour_ms = msSince(start), debug->contour_candidates = candidates, start = Clock::now();
    for (const MarkerCandidate& candidate : candidates) {
      if (!insideARead(candidate)) readCandidate(candidate, "contour", -1);
      else skipped(candidate, "contour", -1);
    }
    if (debug) debug->contour_decode_ms = msSince(start);
  }
  // 2. The size-aware pass, in four phases per octave: its candidate components and the
  // clean quads among them; decoding the clean quads, largest first, so that nothing
  // inside a marker they read is searched (an outline the classic pass read counts as
  // read); the search on what is left, and decoding its candidates; the search again, with
  // the thin-walled holes filled, on the components that hold no marker read (any read, on
  // refined corners or not), and decoding its candidates. A range of sides is
  // searched one octave at a time, each on the image halved as often as needed to bring
  // the octave's sides back to the range's smallest (searchOctaves): the threshold window,
  // the disks and the components then have the sizes they have for the smallest markers,
  // and a marker of 500 px costs what one of 15 px does. Candidates come back in
  // full-resolution pixels and are refined there.
  cv::Mat level = grey;
  int factor = 1;
  for (const SearchOctave& octave : searchOctaves(candidate_params.side_px, params_.octave_ratio)) {
    if (debug) start = Clock::now();
    while (factor < octave.factor) {
      cv::Mat half;
      cv::pyrDown(level, half);
      level = half;
      factor *= 2;
    }
    OctaveDebug* at_octave = nullptr;
    CandidateDebug* stages = nullptr;
    if (debug) {
      at_octave = &debug->octaves.emplace_back();
      at_octave->factor = factor;
      at_octave->sides_px = octave.sides;
      at_octave->grey = level;
      at_octave->pyramid_ms = msSince(start);
      stages = &at_octave->candidates;
    }
    const int index = debug ? static_cast<int>(debug->octaves.size()) - 1 : -1;
    RobustCandidateParams at_level = candidate_params;
    at_level.side_px = {octave.sides.min_px / factor, octave.sides.max_px / factor};
    // pyrDown's pixel x is the centre of its 5-tap kernel at 2x: full-resolution x = factor·x.
    auto toFull = [factor](MarkerCandidate c) {
      for (cv::Point2f& p : c.corners) p *= static_cast<float>(factor);
      c.side_px *= factor;
      return c;
    };
    CandidateComponents components = findCandidateComponents(level, at_level, stages);
    if (debug) start = Clock::now();
    std::vector<std::array<cv::Point2f, 4>> markers;  // clean quads read, in level pixels
    for (const CandidateComponent& component : components.selected) {
      if (!component.clean) continue;
      if (liesInsideAMarker(component, markers)) {
        skipped(toFull(*component.clean), "clean", index);
        continue;
      }
      if (readCandidate(toFull(*component.clean), "clean", index)) markers.push_back(component.clean->corners);
    }
    if (debug) at_octave->decode_clean_ms = msSince(start);
    const std::vector<MarkerCandidate> candidates = searchCandidateComponents(components, markers, stages);
    if (debug) start = Clock::now();
    for (const MarkerCandidate& candidate : candidates) {
      const MarkerCandidate full = toFull(candidate);
      if (!insideARead(full)) readCandidate(full, "search", index);
      else skipped(full, "search", index);
    }
    if (debug) at_octave->decode_ms = msSince(start);
    // The components that read nothing with thin-walled holes left open, searched again
    // with them filled (searchWithThinWalledHoles): every read so far, in level pixels.
    markers.clear();
    for (const Found& f : found) {
      std::array<cv::Point2f, 4> quad = f.marker.corners;
      for (cv::Point2f& p : quad) p /= static_cast<float>(factor);
      markers.push_back(quad);
    }
    const std::vector<MarkerCandidate> retried = searchWithThinWalledHoles(components, markers, stages);
    if (debug) start = Clock::now();  // the search's time is the stages' (masks_ms, quads_ms)
    for (const MarkerCandidate& candidate : retried) {
      const MarkerCandidate full = toFull(candidate);
      if (!insideARead(full)) readCandidate(full, "search, thin walls filled", index);
      else skipped(full, "search, thin walls filled", index);
    }
    if (debug) at_octave->decode_ms += msSince(start);
  }

  // One marker may come out twice (two scales, or an outline found twice): keep the read
  // with the fewest bit errors, of equal reads one on refined corners, and of those the
  // larger outline. Markers neither nest
  // nor overlap: a read whose centre lies inside a kept one's outline, or whose outline holds
  // a kept one's centre, is a quad cut from that marker's cells (with a code that happens to
  // be another id), and is dropped.
  if (debug) start = Clock::now();
  auto area = [](const Found& f) {
    return std::abs(cv::contourArea(std::vector<cv::Point2f>(f.marker.corners.begin(), f.marker.corners.end())));
  };
  std::stable_sort(found.begin(), found.end(), [&](const Found& l, const Found& r) {
    if (l.marker.bit_errors != r.marker.bit_errors) return l.marker.bit_errors < r.marker.bit_errors;
    if (l.refined != r.refined) return l.refined;
    return area(l) > area(r);
  });
  auto inside = [](const cv::Point2f& p, const std::array<cv::Point2f, 4>& quad) {
    return cv::pointPolygonTest(std::vector<cv::Point2f>(quad.begin(), quad.end()), p, false) > 0.0;
  };
  std::vector<MarkerDetection> detections;
  std::vector<cv::Point2f> kept_centres;
  std::vector<double> kept_sides;
  std::vector<const Found*> kept;
  for (const Found& f : found) {
    const cv::Point2f c = centre(f.marker.corners);
    bool duplicate = false;
    for (size_t k = 0; k < kept_centres.size() && !duplicate; ++k) {
      duplicate = detections[k].id == f.marker.id &&
                  cv::norm(c - kept_centres[k]) <
                      params_.duplicate_distance_fraction * std::min(f.side_px, kept_sides[k]);
      duplicate = duplicate || inside(c, kept[k]->marker.corners) || inside(kept_centres[k], f.marker.corners);
    }
    if (duplicate) continue;
    kept.push_back(&f);
    MarkerDetection d;
    d.id = f.marker.id;
    d.bit_errors = f.marker.bit_errors;
    for (int i = 0; i < 4; ++i) d.corners[i] = vpImagePoint(f.marker.corners[i].y, f.marker.corners[i].x);
    d.corner_confidence = f.confidence;
    detections.push_back(d);
    kept_centres.push_back(c);
    kept_sides.push_back(f.side_px);
  }
  if (debug) {
    debug->duplicates_ms = msSince(start);
    debug->total_ms = msSince(call_start);
    debug->detections = detections;
  }
  return detections;
}

namespace {

// vpImage stores its rows contiguously: wrap it without a copy.
cv::Mat greyView(const vpImage<unsigned char>& I) {
  return cv::Mat(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1,
                 const_cast<unsigned char*>(I.bitmap));
}

}  // namespace

std::vector<MarkerDetection> RobustMarkerDetector::detectMarkers(const vpImage<unsigned char>& I) {
  return detectOnGrey(greyView(I));
}

std::vector<MarkerDetection> RobustMarkerDetector::detectMarkersOfSides(const vpImage<unsigned char>& I,
                                                                        const MarkerSideRange& expected_sides_px) {
  return detectOnGrey(greyView(I), nullptr, expected_sides_px);
}

}  // namespace airground::perception
