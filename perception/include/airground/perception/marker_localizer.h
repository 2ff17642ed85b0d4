#pragma once
// The one marker-localisation path of DESIGN.md's perception pipeline: detect the markers
// in a frame, estimate each one's pose CTM (marker_pose.h: IPPE + VVS, ambiguity flag,
// reprojection error), drop those whose white margin the image border cuts, and, when the
// body pose ITB at the frame's time and the camera's mounting BTC are known, place each in
// the inertial frame: ITM = ITB · BTC · CTM (paper eq. 8, frames.h).
//
// The mission's UAV (CameraMarkerLocator), `airground live` (MarkerFrameProcessor) and
// `airground dataset eval` (evaluateDetectors) all go through it.
//
// Like vpDetectorAprilTag::detect(I, tagSize, cam, cMo), the frame's expected marker size
// is given at call time, in the FrameContext: the side a in pixels, a range of sides (a
// tilted view), or the camera's height z over the markers, a = f·d/z (paper section
// III.A.3). The detector is built once and given the sides with each image
// (MarkerDetector::detect(I, sides)); a detector that uses no size (the OpenCV and AprilTag
// baselines) ignores them.
//
//   MarkerLocalizerParams p;
//   p.camera = camera; p.marker_side_m = 0.10; p.bTc = downwardCameraInBody();
//   auto localizer = MarkerLocalizer::create(std::move(*makeMarkerDetector({"robust"})), p);
//   FrameContext frame; frame.camera_height_m = 1.1; frame.iTb = iTb;
//   for (const LocalizedMarker& m : localizer->localize(I, frame)) ... m.detection.id, *m.iTm
//
// Stages: detect() (the detector alone, the part worth timing), then localize() of those
// detections (gate, pose, ITM); localize(I, frame) does both. place() is the pose and ITM of
// one detection, for a caller that knows that marker's side (an evaluation against truth).

#include <memory>
#include <optional>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

#include "airground/core/result.h"
#include "airground/perception/camera_model.h"
#include "airground/perception/marker_detection.h"
#include "airground/perception/marker_detector.h"
#include "airground/perception/marker_fusion.h"
#include "airground/perception/marker_pose.h"

namespace airground::perception {

/// Everything a localizer knows of the camera and the markers, with its defaults.
struct MarkerLocalizerParams {
  /// The calibrated camera. Without it there are no poses: the detections keep whatever
  /// cMo their detector gave them (a detector that poses markers itself), and a frame's
  /// camera_height_m gives no a.
  std::optional<CameraModel> camera;
  /// Side d of the markers' black square (m): the scale of every pose and the d of
  /// a = f·d/z. 0: unknown (no poses, no a from a height).
  double marker_side_m = 0.0;
  /// f of a = f·d/z, pixels; unset: the camera's (px + py) / 2.
  std::optional<double> focal_px;
  /// The camera's pose in the body, BTC: with a frame's iTb, each posed marker's ITM.
  std::optional<vpHomogeneousMatrix> bTc;
  /// The markers' white margin over their side (world's margin / size). 0: unknown, and
  /// the margin gate keeps every detection.
  double margin_over_side = 0.0;
  /// A marker is kept only when this fraction of its white margin lies inside the image on
  /// every side. Where the image border cuts the margin, the corner refiner has no outer
  /// edge to fit and the corners come out shrunk: the pose lands ~10% too far along the
  /// viewing ray (4 cm off, 9 cm below the floor at the lane edges of the mission's default
  /// world). 0 keeps all.
  double margin_inside_image = 1.0;
  /// How poses are estimated (IPPE + VVS, ambiguity thresholds).
  MarkerPoseParams pose;
};

/// Checks the parameters (sizes, fractions, the focal length); the error names the field.
Status validate(const MarkerLocalizerParams& params);

/// What is known of one frame when it is localized.
struct FrameContext {
  /// The expected side a of a marker in this image, in pixels. Wins over the two below.
  std::optional<double> expected_side_px;
  /// Or the range of sides (pixels) when one a does not cover the view (a tilted camera of
  /// known pose sees the floor at several depths: floor_view.h). Wins over camera_height_m.
  std::optional<MarkerSideRange> expected_side_range_px;
  /// The camera's height z over the markers' plane (m): a = f·d/z with the localizer's f
  /// and d (paper III.A.3). Ignored without a marker side, or without both a camera and
  /// MarkerLocalizerParams::focal_px.
  std::optional<double> camera_height_m;
  /// The body's pose ITB at the frame's time: with MarkerLocalizerParams::bTc, each posed
  /// marker gets its ITM.
  std::optional<vpHomogeneousMatrix> iTb;
};

/// One marker seen in one frame, placed as far as the frame allows.
struct LocalizedMarker {
  /// Id, corners (TL, TR, BR, BL) and, when posed, cMo (CTM), reprojection error, ambiguity.
  MarkerDetection detection;
  /// ITM = ITB · BTC · CTM, when the frame had an iTb, the localizer a BTC, and the marker
  /// a pose.
  std::optional<vpHomogeneousMatrix> iTm;
  /// Distance of the marker's centre (mean of its corners) to the principal point (u0, v0),
  /// pixels; 0 without a camera.
  double distance_to_image_centre_px = 0.0;

  /// The sighting MarkerFusion takes: ITM's translation and what it is worth. Needs iTm.
  MarkerObservation observation() const;
};

class MarkerLocalizer {
public:
  /// Parameters must pass validate(); create() checks them (and that there is a detector).
  MarkerLocalizer(std::unique_ptr<MarkerDetector> detector, MarkerLocalizerParams params);
  static Result<MarkerLocalizer> create(std::unique_ptr<MarkerDetector> detector, MarkerLocalizerParams params);

  const MarkerLocalizerParams& params() const { return params_; }
  /// The one detector, built by the caller and kept for the localizer's life.
  const MarkerDetector& detector() const { return *detector_; }

  /// The sides (pixels) this frame's markers are expected to have: [a, a] for
  /// expected_side_px, else expected_side_range_px, else [a, a] for a = f·d/camera_height_m;
  /// nothing when none is given (or it is no side: not finite, not 0 < min <= max).
  std::optional<MarkerSideRange> expectedSides(const FrameContext& frame) const;

  /// Stage 1: the detector on I with this frame's sides (expectedSides). The detections keep
  /// what the detector filled in; they are also the detector's detections() until the next call.
  const std::vector<MarkerDetection>& detect(const vpImage<unsigned char>& I, const FrameContext& frame);

  /// Stage 2: of detections in an image of width × height pixels, those the margin gate
  /// keeps (marginInsideImage), each posed with marker_side_m (when a camera and a side are
  /// known) and placed in I (when the frame has an iTb and the localizer a BTC). In the
  /// detector's order.
  std::vector<LocalizedMarker> localize(std::vector<MarkerDetection> detections, unsigned width, unsigned height,
                                        const FrameContext& frame) const;

  /// Both stages on one image.
  std::vector<LocalizedMarker> localize(const vpImage<unsigned char>& I, const FrameContext& frame);

  /// The pose (with a marker of side `side_m`; replaced, or cleared when it cannot be
  /// estimated) and ITM of one detection, without the gate. Without a camera or with a side
  /// ≤ 0, the detection's own cMo stays.
  LocalizedMarker place(MarkerDetection detection, double side_m, const FrameContext& frame) const;

  /// Whether margin_inside_image of the marker's white margin (margin_over_side of its mean
  /// side in pixels) lies between each corner and each border of a width × height image;
  /// always true when either fraction is 0.
  bool marginInsideImage(const MarkerDetection& detection, unsigned width, unsigned height) const;

private:
  std::unique_ptr<MarkerDetector> detector_;
  MarkerLocalizerParams params_;
};

}  // namespace airground::perception
