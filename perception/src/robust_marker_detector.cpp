#include "airground/perception/robust_marker_detector.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace airground::perception {

Status validate(const RobustMarkerDetectorParams& params) {
  if (params.dictionary.empty() || params.dictionary->markerSize <= 0) {
    return makeError("robust detector: no dictionary given");
  }
  if (params.decoder.border_bits < 1) {
    return makeError("robust detector: border_bits must be at least 1");
  }
  if (params.altitude_m) {
    if (!(*params.altitude_m > 0.0)) return makeError("robust detector: altitude must be > 0 m");
    if (!(params.marker_side_m > 0.0)) {
      return makeError("robust detector: marker size must be > 0 m");
    }
    if (!(params.focal_px > 0.0)) return makeError("robust detector: focal length must be > 0 px");
  } else if (!(params.side_range_px.min_px > 0.0) ||
             !(params.side_range_px.max_px >= params.side_range_px.min_px)) {
    return makeError("robust detector: marker side range must satisfy 0 < min <= max pixels");
  }
  const double t = params.candidates.side_tolerance;
  if (!(t > 0.0 && t < 1.0)) return makeError("robust detector: side_tolerance must be in (0, 1)");
  return okStatus();
}

MarkerSideRange searchedSideRange(const RobustMarkerDetectorParams& params) {
  if (params.altitude_m) {
    const double a = expectedMarkerSidePx(params.focal_px, params.marker_side_m, *params.altitude_m);
    return {a, a};
  }
  return params.side_range_px;
}

RobustMarkerDetector::RobustMarkerDetector(RobustMarkerDetectorParams params)
    : params_(std::move(params)), candidate_params_(params_.candidates) {
  candidate_params_.side_px = searchedSideRange(params_);
  candidate_params_.marker_bits = params_.dictionary->markerSize + 2 * params_.decoder.border_bits;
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

double meanSide(const std::array<cv::Point2f, 4>& corners) {
  double perimeter = 0.0;
  for (int i = 0; i < 4; ++i) perimeter += cv::norm(corners[(i + 1) % 4] - corners[i]);
  return perimeter / 4.0;
}

}  // namespace

std::vector<MarkerDetection> RobustMarkerDetector::detectOnGrey(const cv::Mat& grey) const {
  struct Found {
    DecodedMarker marker;
    double side_px;
  };
  std::vector<Found> found;
  // Outlines already read (centre, side): the same outline found at another scale is not
  // refined and decoded again.
  std::vector<std::pair<cv::Point2f, double>> read;
  auto alreadyRead = [&](const cv::Point2f& c, double side) {
    return std::any_of(read.begin(), read.end(), [&](const auto& r) {
      return cv::norm(c - r.first) < params_.same_outline_fraction * std::min(side, r.second) &&
             std::abs(side - r.second) < params_.same_outline_fraction * std::min(side, r.second);
    });
  };
  // Candidates that did not decode, kept so that a clean quad checked during the search
  // is not decoded again when it comes back with the other candidates.
  std::vector<std::array<cv::Point2f, 4>> unread;
  // Refines and decodes a candidate, once per outline; true when it is a marker.
  auto readCandidate = [&](const MarkerCandidate& candidate) {
    const cv::Point2f c = centre(candidate.corners);
    const double side = meanSide(candidate.corners);
    if (alreadyRead(c, side)) return true;
    if (std::find(unread.begin(), unread.end(), candidate.corners) != unread.end()) return false;
    // Refine before decoding: the refined outline samples the cells better than the
    // candidate's, whose corners the opening rounded off.
    const std::optional<std::array<cv::Point2f, 4>> refined =
        refineMarkerCorners(grey, candidate.corners, params_.refiner);
    const std::optional<DecodedMarker> marker = decodeMarker(
        grey, refined ? *refined : candidate.corners, *params_.dictionary, params_.decoder);
    if (!marker) {
      unread.push_back(candidate.corners);
      return false;
    }
    found.push_back({*marker, candidate.side_px});
    read.emplace_back(c, side);
    return true;
  };
  // Clean markers are read while the candidates are searched, so that nothing inside them
  // is searched; the other candidates after.
  for (const MarkerCandidate& candidate : detectCandidates(grey, candidate_params_, readCandidate)) {
    readCandidate(candidate);
  }

  // One marker may come out twice (two scales, or an outline found twice): keep the read
  // with the fewest bit errors.
  std::stable_sort(found.begin(), found.end(), [](const Found& l, const Found& r) {
    return l.marker.bit_errors < r.marker.bit_errors;
  });
  std::vector<MarkerDetection> detections;
  std::vector<cv::Point2f> kept_centres;
  std::vector<double> kept_sides;
  for (const Found& f : found) {
    const cv::Point2f c = centre(f.marker.corners);
    bool duplicate = false;
    for (size_t k = 0; k < kept_centres.size() && !duplicate; ++k) {
      duplicate = detections[k].id == f.marker.id &&
                  cv::norm(c - kept_centres[k]) <
                      params_.duplicate_distance_fraction * std::min(f.side_px, kept_sides[k]);
    }
    if (duplicate) continue;
    MarkerDetection d;
    d.id = f.marker.id;
    d.bit_errors = f.marker.bit_errors;
    for (int i = 0; i < 4; ++i) d.corners[i] = vpImagePoint(f.marker.corners[i].y, f.marker.corners[i].x);
    detections.push_back(d);
    kept_centres.push_back(c);
    kept_sides.push_back(f.side_px);
  }
  return detections;
}

std::vector<MarkerDetection> RobustMarkerDetector::detectMarkers(const vpImage<unsigned char>& I) {
  // vpImage stores its rows contiguously: wrap it without a copy.
  const cv::Mat grey(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1,
                     const_cast<unsigned char*>(I.bitmap));
  return detectOnGrey(grey);
}

}  // namespace airground::perception
