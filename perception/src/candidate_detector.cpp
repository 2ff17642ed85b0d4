#include "airground/perception/candidate_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace airground::perception {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The shortcut for a clean marker: when the component has a single outline (holes do not
// change it) whose Douglas-Peucker polygon is a marker quad at the scale its perimeter
// suggests, and that scale fills every hole a larger one would, the opening would return
// that quad with rounded corners: take it as it is.
std::optional<MarkerCandidate> cleanQuad(const ComponentMask& alone, const MaskHoles& holes,
                                         const std::vector<ScaleSettings>& scales) {
  if (holes.outer.size() != 1) return std::nullopt;
  const std::vector<cv::Point>& outline = holes.outer.front();
  const double side = cv::arcLength(outline, true) / 4.0;
  const ScaleSettings* nearest = nullptr;
  for (const ScaleSettings& s : scales) {
    if (side >= s.window.min_side_px && side <= s.window.max_side_px &&
        (!nearest || std::abs(std::log(side / s.a)) < std::abs(std::log(side / nearest->a)))) {
      nearest = &s;
    }
  }
  if (!nearest) return std::nullopt;
  for (const int extent : holes.extent_px) {
    if (extent > nearest->max_hole_extent_px && extent <= scales.back().max_hole_extent_px) {
      return std::nullopt;  // that scale would not fill this hole: not the same mask
    }
  }
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(outline, polygon, nearest->epsilon_px, true);
  if (polygon.size() != 4) return std::nullopt;
  std::vector<cv::Point2f> quad;
  for (const cv::Point& v : polygon) quad.emplace_back(cv::Point2f(v + alone.offset));
  if (!isMarkerQuad(quad, nearest->window)) return std::nullopt;
  return clockwiseCandidate(quad, nearest->a);
}

// Whether every point of the outline (in mask coordinates) lies inside the quad.
bool outlineInsideQuad(const std::vector<cv::Point>& outline, cv::Point offset,
                       const std::array<cv::Point2f, 4>& quad) {
  const std::vector<cv::Point2f> polygon(quad.begin(), quad.end());
  return std::all_of(outline.begin(), outline.end(), [&](const cv::Point& p) {
    return cv::pointPolygonTest(polygon, cv::Point2f(p + offset), false) > 0.0;
  });
}

// Stages 4-6 at every scale on one component; candidates inside the image border are added
// to `candidates`.
// With drop_thin_walls, the thin-walled holes are moved to component.thin_walled first.
void searchComponent(const CandidateComponents& found, CandidateComponent& component,
                     std::vector<MarkerCandidate>& candidates, CandidateDebug* debug,
                     bool drop_thin_walls) {
  const std::vector<ScaleSettings>& scales = found.scales;
  const bool closes = found.closes;
  Clock::time_point start;
  if (debug) start = Clock::now();
  const int label = component.label;
  const ComponentMask& alone = component.alone;
  MaskHoles& holes = component.holes;  // thin-walled holes are dropped below
  const cv::Rect box = found.components.box(label);
  const int area = found.components.area(label);
  double radius = 1e9;
  if (!closes) {
    if (scales.size() > 1) {
      cv::Mat filled = alone.mask.clone();
      fillHoles(filled, holes, 1e9);
      radius = inscribedRadius(filled);
    }
    // The holes serve every scale: walls judged at the smallest module (the most holes
    // kept), so that larger scales still fill a superset, as the incremental filling needs.
    // Not for a component that cannot hold a marker even with every hole filled (the
    // scale loop below stops at once).
    if (drop_thin_walls && radius + 1.5 >= 0.5 * scales.front().window.min_side_px) {
      dropThinWalledHoles(alone.mask, holes, scales.front().min_hole_wall_px,
                          scales.back().max_hole_extent_px, &component.thin_walled);
    }
  }
  // Without a closing, the hole-filled mask only grows with the scale (larger scales
  // fill larger holes): fill incrementally, and reuse the opening's outlines while
  // neither the filled holes nor the disk change.
  cv::Mat filled = alone.mask.clone();
  double filled_up_to = -1.0;
  double filled_radius = scales.size() > 1 && holes.contours.empty() ? radius : -1.0;
  const cv::Mat* last_disk = nullptr;
  std::vector<std::vector<cv::Point>> outlines;
  for (const ScaleSettings& s : scales) {
    const double min_side = s.window.min_side_px;
    if (area < s.min_area_px || box.width < min_side || box.height < min_side) break;
    // A marker of side ≥ min_side holds a disk of radius about min_side/2 once its code
    // cells are filled; filling fewer holes only shrinks it (1.5 px: distance rounding).
    if (radius + 1.5 < 0.5 * min_side) break;
    ComponentMask mask{cv::Mat(), alone.offset};
    if (closes) {
      mask.mask = alone.mask.clone();
      if (s.closing_px > 1) cv::morphologyEx(mask.mask, mask.mask, cv::MORPH_CLOSE, diskElement(s.closing_px));
      if (s.max_hole_extent_px > 0.0) {
        MaskHoles closed_holes = findHoles(mask.mask);
        dropThinWalledHoles(mask.mask, closed_holes, s.min_hole_wall_px, s.max_hole_extent_px);
        fillHoles(mask.mask, closed_holes, s.max_hole_extent_px);
      }
      if (!s.opening.empty()) cv::morphologyEx(mask.mask, mask.mask, cv::MORPH_OPEN, s.opening);
      outlines = extractOutlines(mask);
      if (debug) debug->masks.push_back({label, s.a, {mask.mask.clone(), mask.offset}});
    } else {
      bool grew = false;
      for (size_t h = 0; h < holes.contours.size(); ++h) {
        const int extent = holes.extent_px[h];
        if (extent > filled_up_to && extent <= s.max_hole_extent_px) {
          fillContour(filled, holes.contours[h]);
          grew = true;
        }
      }
      filled_up_to = std::max(filled_up_to, s.max_hole_extent_px);
      // The same bound on the mask as filled at this scale: a thin ring whose hole this
      // scale does not fill holds no marker-sized disk (larger scales may fill it).
      if (grew || filled_radius < 0.0) filled_radius = inscribedRadius(filled);
      if (filled_radius + 1.5 < 0.5 * min_side) continue;
      const bool same_disk = last_disk && last_disk->size() == s.opening.size();
      if (grew || !same_disk || outlines.empty()) {
        if (s.opening.empty()) mask.mask = filled;
        else cv::morphologyEx(filled, mask.mask, cv::MORPH_OPEN, s.opening);
        outlines = extractOutlines(mask);
        if (debug) debug->masks.push_back({label, s.a, {mask.mask.clone(), mask.offset}});
      }
      last_disk = &s.opening;
    }
    if (debug) debug->masks_ms += msSince(start), start = Clock::now();
    for (const auto& outline : outlines) {
      if (static_cast<double>(outline.size()) > s.max_outline_px) {
        if (debug) debug->quads.push_back({{}, outline, label, s.a, false, "outline too long"});
        continue;
      }
      const std::optional<std::vector<cv::Point2f>> quad =
          approximateQuad(outline, s.epsilon_px, s.max_epsilon_px, s.inlier_px, s.window);
      if (quad && isMarkerQuad(*quad, s.window)) {
        // Stage 6's border rule, as each candidate is found.
        MarkerCandidate candidate = clockwiseCandidate(*quad, s.a);
        candidate.near_image_border =
            !insideImageBorder(candidate.corners, found.image_size, found.min_border_distance_px);
        candidates.push_back(candidate);
        if (debug) {
          debug->quads.push_back({std::vector<cv::Point2f>(candidate.corners.begin(), candidate.corners.end()),
                                  {}, label, s.a, false, ""});
        }
      } else if (debug) {
        debug->quads.push_back({quad ? *quad : std::vector<cv::Point2f>{},
                                quad ? std::vector<cv::Point>{} : outline, label, s.a, false,
                                quad ? quadRejection(*quad, s.window) : "no quad"});
      }
    }
    if (debug) debug->quads_ms += msSince(start), start = Clock::now();
  }
  if (debug) debug->masks_ms += msSince(start);
}

}  // namespace

CandidateComponents findCandidateComponents(const cv::Mat& grey,
                                            const RobustCandidateParams& params,
                                            CandidateDebug* debug) {
  CandidateComponents found;
  found.image_size = grey.size();
  found.min_border_distance_px = params.min_border_distance_px;
  found.scales = scaleSettings(params, std::hypot(grey.cols, grey.rows));
  const std::vector<ScaleSettings>& scales = found.scales;
  if (scales.empty()) return found;
  Clock::time_point start;
  if (debug) {
    for (const ScaleSettings& s : scales) debug->scales_px.push_back(s.a);
    start = Clock::now();
  }

  // Stages 1-2 do not depend on the scale: once per image. The window is that of the
  // scales' geometric middle: within an octave (sides a to 2a) it is off by at most √2 at
  // either end. At the smallest scale's window, a marker at the top of the octave (module
  // twice as large) came out as a hollow ring broken by its code, and was lost where a
  // stroke touched it (strokes preset, seed 2030, side unknown: stroked recall 89.0% ->
  // 93.4%; paper preset, 200 frames seed 1: 97.3% -> 99.5%).
  const cv::Mat dark = thresholdDarkAdaptive(grey, thresholdWindowPx(params, std::sqrt(scales.front().a * scales.back().a)),
                                             params.threshold_offset);
  if (debug) debug->threshold_ms += msSince(start), debug->dark = dark, start = Clock::now();
  found.components = labelDarkComponents(dark);
  const DarkComponents& components = found.components;

  int margin = 1;  // the closing's reach, plus the one background pixel findHoles needs
  for (const ScaleSettings& s : scales) {
    margin = std::max(margin, s.closing_px / 2 + 1);
    found.closes = found.closes || s.closing_px > 1;
  }
  // The smallest scale's window admits every component a larger one does.
  std::vector<int> by_size = selectComponentsOfMarkerSize(
      components, scales.front().min_area_px, scales.front().window.min_side_px);
  // Larger components first, so that a marker is read before what lies inside it.
  std::stable_sort(by_size.begin(), by_size.end(), [&](int l, int r) {
    return components.box(l).area() > components.box(r).area();
  });
  if (debug) {
    debug->components_ms += msSince(start);
    debug->components = components;
    debug->selected = by_size;
    start = Clock::now();
  }

  // Once per component: the component alone and its holes (without a closing they do not
  // depend on the scale), and the clean markers taken as they are.
  found.selected.reserve(by_size.size());
  for (const int label : by_size) {
    CandidateComponent c{label, isolateComponent(components, label, margin), {}, false, {}, {}};
    if (!found.closes) {
      c.holes = findHoles(c.alone.mask);
      if (!params.fill_holes) c.holes.contours.clear(), c.holes.extent_px.clear();
      if (params.take_clean_quads_directly) {
        if (std::optional<MarkerCandidate> direct = cleanQuad(c.alone, c.holes, scales)) {
          c.taken_as_is = true;
          // Stage 6's border rule.
          direct->near_image_border = !insideImageBorder(direct->corners, grey.size(), params.min_border_distance_px);
          c.clean = direct;
          if (debug) {
            debug->quads.push_back({std::vector<cv::Point2f>(direct->corners.begin(), direct->corners.end()),
                                    {}, label, direct->side_px, true, ""});
          }
        }
      }
    }
    found.selected.push_back(std::move(c));
  }
  if (debug) debug->isolate_ms += msSince(start);
  return found;
}

bool liesInsideAMarker(const CandidateComponent& component,
                       const std::vector<std::array<cv::Point2f, 4>>& markers) {
  return !component.holes.outer.empty() &&
         std::any_of(markers.begin(), markers.end(), [&](const std::array<cv::Point2f, 4>& quad) {
           return outlineInsideQuad(component.holes.outer.front(), component.alone.offset, quad);
         });
}

std::vector<MarkerCandidate> searchCandidateComponents(
    CandidateComponents& found, const std::vector<std::array<cv::Point2f, 4>>& markers,
    CandidateDebug* debug) {
  std::vector<MarkerCandidate> candidates;
  for (CandidateComponent& component : found.selected) {
    // A clean quad near the image border that did not read gives nothing at any scale (the
    // border cuts it: its outline follows the border); one that read is the marker; one
    // that did not may be a stroke and the marker's border, to open.
    if (component.taken_as_is &&
        (!component.clean || component.clean->near_image_border ||
         std::find(markers.begin(), markers.end(), component.clean->corners) != markers.end())) {
      continue;
    }
    if (liesInsideAMarker(component, markers)) {  // markers do not nest
      if (debug) debug->inside_marker.push_back(component.label);
      continue;
    }
    searchComponent(found, component, candidates, debug, true);
  }
  return candidates;
}

std::vector<MarkerCandidate> searchWithThinWalledHoles(
    CandidateComponents& found, const std::vector<std::array<cv::Point2f, 4>>& markers,
    CandidateDebug* debug) {
  std::vector<MarkerCandidate> candidates;
  for (CandidateComponent& component : found.selected) {
    MaskHoles& thin = component.thin_walled;
    if (thin.contours.empty() || component.holes.outer.empty()) continue;
    const std::vector<cv::Point>& outline = component.holes.outer.front();
    const bool holds_a_read = std::any_of(markers.begin(), markers.end(), [&](const std::array<cv::Point2f, 4>& quad) {
      const cv::Point2f c = 0.25f * (quad[0] + quad[1] + quad[2] + quad[3]) - cv::Point2f(component.alone.offset);
      return cv::pointPolygonTest(outline, c, false) > 0.0;
    });
    if (holds_a_read) continue;
    for (size_t h = 0; h < thin.contours.size(); ++h) {
      component.holes.contours.push_back(std::move(thin.contours[h]));
      component.holes.extent_px.push_back(thin.extent_px[h]);
    }
    thin = {};
    if (debug) debug->thin_walled_retried.push_back(component.label);
    searchComponent(found, component, candidates, debug, false);
  }
  return candidates;
}

std::vector<MarkerCandidate> detectCandidates(const cv::Mat& grey,
                                              const RobustCandidateParams& params) {
  CandidateComponents found = findCandidateComponents(grey, params);
  std::vector<MarkerCandidate> candidates;
  std::vector<std::array<cv::Point2f, 4>> clean;  // as if each read, as a marker would
  for (const CandidateComponent& component : found.selected) {
    if (component.clean) candidates.push_back(*component.clean), clean.push_back(component.clean->corners);
  }
  const std::vector<MarkerCandidate> searched = searchCandidateComponents(found, clean);
  candidates.insert(candidates.end(), searched.begin(), searched.end());
  return candidates;
}

}  // namespace airground::perception
