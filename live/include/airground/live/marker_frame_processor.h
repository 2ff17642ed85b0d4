#pragma once
// What the live pipeline does with one frame: perception's MarkerLocalizer detects the
// markers (corners), estimates each one's pose CTM, and, when a body pose ITB and the camera
// extrinsics BTC are known, places it in the inertial frame (ITM = ITB · BTC · CTM); each
// placed marker is fused with the earlier observations of the same id (perception's
// MarkerFusion, running means only). The result, FrameReport, is what one JSON line carries.

#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/live/body_pose_source.h"
#include "airground/live/frame_queue.h"
#include "airground/perception/marker_detection.h"
#include "airground/perception/marker_fusion.h"
#include "airground/perception/marker_localizer.h"

namespace airground::live {

struct MarkerReport {
  perception::MarkerDetection detection;
  std::optional<vpHomogeneousMatrix> iTm;
  /// This id's running mean over all frames so far, this one included.
  std::optional<perception::RunningMarkerMean> fused;
};

struct FrameReport {
  std::int64_t frame = 0;
  double stamp_s = 0.0;
  double captured_unix_s = 0.0;
  std::optional<vpHomogeneousMatrix> iTb;
  std::vector<MarkerReport> markers;
};

class MarkerFrameProcessor {
public:
  /// The localizer poses markers when it has a camera and a marker side (else detections
  /// keep the detector's own poses, if any) and places them with its BTC and each frame's
  /// body pose from `poses` (may be null; it must outlive the processor). With
  /// camera_height_m (`--altitude`), every frame gives the detector a = f·d/z.
  MarkerFrameProcessor(perception::MarkerLocalizer localizer, BodyPoseSource* poses,
                       std::optional<double> camera_height_m = std::nullopt);

  FrameReport process(const Frame& frame);
  const perception::MarkerLocalizer& localizer() const { return localizer_; }
  const perception::MarkerFusion& fusion() const { return fusion_; }

private:
  perception::MarkerLocalizer localizer_;
  BodyPoseSource* poses_;
  std::optional<double> camera_height_m_;
  perception::MarkerFusion fusion_{{}, perception::MarkerFusion::Keep::kRunningMeansOnly};
};

/// The JSON object of one frame ("airground live v1", documented in docs/live.md):
/// {"frame", "stamp_s", "captured_unix_s", "latency_ms", "iTb"?, "detections": [{"id",
/// "corners" [[u,v]×4], "bit_errors", "cTm"? {"t","q"}, "reprojection_error_px",
/// "ambiguous", "iTm"?, "fused"? {"position","spread_m","observations"}}]}.
nlohmann::json toJson(const FrameReport& report, double latency_ms);

/// {"t": [x, y, z], "q": [w, x, y, z]} (Hamilton, scalar first).
nlohmann::json poseJson(const vpHomogeneousMatrix& T);

}  // namespace airground::live
