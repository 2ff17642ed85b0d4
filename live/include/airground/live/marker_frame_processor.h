#pragma once
// What the live pipeline does with one frame: detect the markers (corners), estimate
// each one's pose CTM, and, when a body pose ITB and the camera extrinsics BTC are known,
// place it in the inertial frame (ITM = ITB · BTC · CTM) and fuse it with the earlier
// observations of the same id. The result, FrameReport, is what one JSON line carries.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/live/body_pose_source.h"
#include "airground/live/frame_queue.h"
#include "airground/live/marker_fusion.h"
#include "airground/perception/marker_detection.h"
#include "airground/perception/marker_detector.h"

namespace airground::live {

struct MarkerReport {
  perception::MarkerDetection detection;
  std::optional<vpHomogeneousMatrix> iTm;
  std::optional<FusedMarker> fused;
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
  /// Fills cMo of the detections whose pose can be estimated (a detector that already
  /// fills it needs none: pass an empty function).
  using PoseEstimator = std::function<void(std::vector<perception::MarkerDetection>&)>;

  /// poses and bTc may be absent: then no ITM is computed. The references must outlive
  /// the processor.
  MarkerFrameProcessor(perception::MarkerDetector& detector, PoseEstimator add_poses,
                       BodyPoseSource* poses, std::optional<vpHomogeneousMatrix> bTc);

  FrameReport process(const Frame& frame);
  const MarkerFusion& fusion() const { return fusion_; }

private:
  perception::MarkerDetector& detector_;
  PoseEstimator add_poses_;
  BodyPoseSource* poses_;
  std::optional<vpHomogeneousMatrix> bTc_;
  MarkerFusion fusion_;
};

/// The JSON object of one frame ("airground live v1", documented in docs/live.md):
/// {"frame", "stamp_s", "captured_unix_s", "latency_ms", "iTb"?, "detections": [{"id",
/// "corners" [[u,v]×4], "bit_errors", "cTm"? {"t","q"}, "reprojection_error_px",
/// "ambiguous", "iTm"?, "fused"? {"position","spread_m","observations"}}]}.
nlohmann::json toJson(const FrameReport& report, double latency_ms);

/// {"t": [x, y, z], "q": [w, x, y, z]} (Hamilton, scalar first).
nlohmann::json poseJson(const vpHomogeneousMatrix& T);

}  // namespace airground::live
