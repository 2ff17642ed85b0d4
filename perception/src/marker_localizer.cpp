#include "airground/perception/marker_localizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "airground/perception/frames.h"

namespace airground::perception {
namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

std::optional<MarkerSideRange> sidesIfValid(const MarkerSideRange& r) {
  if (positiveFinite(r.min_px) && std::isfinite(r.max_px) && r.max_px >= r.min_px) return r;
  return std::nullopt;
}

}  // namespace

Status validate(const MarkerLocalizerParams& params) {
  if (!std::isfinite(params.marker_side_m) || params.marker_side_m < 0.0)
    return makeError("marker localizer: marker_side_m must be >= 0 m and finite");
  if (params.focal_px && !positiveFinite(*params.focal_px))
    return makeError("marker localizer: focal_px must be > 0 px and finite");
  if (params.camera && !params.focal_px &&
      !positiveFinite(0.5 * (params.camera->intrinsics.get_px() + params.camera->intrinsics.get_py())))
    return makeError("marker localizer: the camera's focal length must be > 0 px and finite");
  if (!std::isfinite(params.margin_over_side) || params.margin_over_side < 0.0)
    return makeError("marker localizer: margin_over_side must be >= 0 and finite");
  if (!std::isfinite(params.margin_inside_image) || params.margin_inside_image < 0.0)
    return makeError("marker localizer: margin_inside_image must be >= 0 and finite");
  return okStatus();
}

MarkerObservation LocalizedMarker::observation() const {
  MarkerObservation o;
  if (iTm) o.position = Eigen::Vector3d((*iTm)[0][3], (*iTm)[1][3], (*iTm)[2][3]);
  o.distance_to_image_centre_px = distance_to_image_centre_px;
  o.reprojection_error_px = detection.reprojection_error_px;
  return o;
}

MarkerLocalizer::MarkerLocalizer(std::unique_ptr<MarkerDetector> detector, MarkerLocalizerParams params)
    : detector_(std::move(detector)), params_(std::move(params)) {}

Result<MarkerLocalizer> MarkerLocalizer::create(std::unique_ptr<MarkerDetector> detector,
                                                MarkerLocalizerParams params) {
  if (!detector) return makeError("marker localizer: no detector given");
  if (const Status status = validate(params); !status) return status.error();
  return MarkerLocalizer(std::move(detector), std::move(params));
}

std::optional<MarkerSideRange> MarkerLocalizer::expectedSides(const FrameContext& frame) const {
  if (frame.expected_side_px) return sidesIfValid({*frame.expected_side_px, *frame.expected_side_px});
  if (frame.expected_side_range_px) return sidesIfValid(*frame.expected_side_range_px);
  if (!frame.camera_height_m || !positiveFinite(*frame.camera_height_m) || !(params_.marker_side_m > 0.0))
    return std::nullopt;
  if (!params_.focal_px && !params_.camera) return std::nullopt;
  const double f = params_.focal_px
                       ? *params_.focal_px
                       : 0.5 * (params_.camera->intrinsics.get_px() + params_.camera->intrinsics.get_py());
  // a = f·d/z (paper, section III.A.3).
  const double a = f * params_.marker_side_m / *frame.camera_height_m;
  return sidesIfValid({a, a});
}

const std::vector<MarkerDetection>& MarkerLocalizer::detect(const vpImage<unsigned char>& I,
                                                            const FrameContext& frame) {
  if (const std::optional<MarkerSideRange> sides = expectedSides(frame)) detector_->detect(I, *sides);
  else detector_->detect(I);
  return detector_->detections();
}

bool MarkerLocalizer::marginInsideImage(const MarkerDetection& d, unsigned width, unsigned height) const {
  if (!(params_.margin_inside_image > 0.0 && params_.margin_over_side > 0.0)) return true;
  double side = 0.0, border = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 4; ++k) {
    const vpImagePoint& c = d.corners[k];
    side += vpImagePoint::distance(c, d.corners[(k + 1) % 4]) / 4.0;
    border = std::min({border, c.get_u(), c.get_v(), width - 1.0 - c.get_u(), height - 1.0 - c.get_v()});
  }
  return border >= params_.margin_inside_image * params_.margin_over_side * side;
}

LocalizedMarker MarkerLocalizer::place(MarkerDetection detection, double side_m, const FrameContext& frame) const {
  LocalizedMarker m;
  m.detection = std::move(detection);
  MarkerDetection& d = m.detection;
  if (params_.camera && side_m > 0.0) {
    const Result<MarkerPose> pose = estimateMarkerPose(d.corners, side_m, *params_.camera, params_.pose);
    if (pose) {
      d.cMo = pose->cMo;
      d.reprojection_error_px = pose->reprojection_error_px;
      d.ambiguous = pose->ambiguous;
    } else {
      d.cMo.reset();
    }
  }
  if (params_.camera) {
    double u = 0.0, v = 0.0;
    for (const vpImagePoint& c : d.corners) u += c.get_u() / 4.0, v += c.get_v() / 4.0;
    m.distance_to_image_centre_px =
        std::hypot(u - params_.camera->intrinsics.get_u0(), v - params_.camera->intrinsics.get_v0());
  }
  // ITM = ITB · BTC · CTM (paper eq. 8).
  if (d.cMo && frame.iTb && params_.bTc) m.iTm = markerInInertialFrame(*frame.iTb, *params_.bTc, *d.cMo);
  return m;
}

std::vector<LocalizedMarker> MarkerLocalizer::localize(std::vector<MarkerDetection> detections, unsigned width,
                                                       unsigned height, const FrameContext& frame) const {
  std::vector<LocalizedMarker> located;
  located.reserve(detections.size());
  for (MarkerDetection& d : detections) {
    if (!marginInsideImage(d, width, height)) continue;
    located.push_back(place(std::move(d), params_.marker_side_m, frame));
  }
  return located;
}

std::vector<LocalizedMarker> MarkerLocalizer::localize(const vpImage<unsigned char>& I, const FrameContext& frame) {
  return localize(detect(I, frame), I.getWidth(), I.getHeight(), frame);
}

}  // namespace airground::perception
