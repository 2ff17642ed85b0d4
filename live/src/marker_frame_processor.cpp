#include "airground/live/marker_frame_processor.h"

#include <visp3/core/vpQuaternionVector.h>

namespace airground::live {

MarkerFrameProcessor::MarkerFrameProcessor(perception::MarkerDetector& detector, PoseEstimator add_poses,
                                           BodyPoseSource* poses, std::optional<vpHomogeneousMatrix> bTc)
    : detector_(detector), add_poses_(std::move(add_poses)), poses_(poses), bTc_(std::move(bTc)) {}

FrameReport MarkerFrameProcessor::process(const Frame& frame) {
  FrameReport report;
  report.frame = frame.index;
  report.stamp_s = frame.stamp_s;
  report.captured_unix_s = frame.captured_unix_s;
  detector_.detect(frame.image);
  std::vector<perception::MarkerDetection> detections = detector_.detections();
  if (add_poses_) add_poses_(detections);
  if (poses_ && bTc_) report.iTb = poses_->poseAt(frame.stamp_s);
  report.markers.reserve(detections.size());
  for (perception::MarkerDetection& d : detections) {
    MarkerReport m;
    if (report.iTb && d.cMo) {
      m.iTm = *report.iTb * *bTc_ * *d.cMo;  // ITM = ITB · BTC · CTM (DESIGN.md, frames)
      m.fused = fusion_.add(d.id, m.iTm->getTranslationVector());
    }
    m.detection = std::move(d);
    report.markers.push_back(std::move(m));
  }
  return report;
}

nlohmann::json poseJson(const vpHomogeneousMatrix& T) {
  vpQuaternionVector q;
  T.extract(q);
  const vpTranslationVector t = T.getTranslationVector();
  return {{"t", {t[0], t[1], t[2]}}, {"q", {q.w(), q.x(), q.y(), q.z()}}};
}

nlohmann::json toJson(const FrameReport& report, double latency_ms) {
  nlohmann::json detections = nlohmann::json::array();
  for (const MarkerReport& m : report.markers) {
    const perception::MarkerDetection& d = m.detection;
    nlohmann::json corners = nlohmann::json::array();
    for (const vpImagePoint& c : d.corners) corners.push_back({c.get_u(), c.get_v()});
    nlohmann::json j = {{"id", d.id}, {"corners", corners}, {"bit_errors", d.bit_errors}};
    if (d.cMo) {
      j["cTm"] = poseJson(*d.cMo);
      j["reprojection_error_px"] = d.reprojection_error_px;
      j["ambiguous"] = d.ambiguous;
    }
    if (m.iTm) j["iTm"] = poseJson(*m.iTm);
    if (m.fused) {
      const vpTranslationVector& p = m.fused->position;
      j["fused"] = {{"position", {p[0], p[1], p[2]}},
                    {"spread_m", m.fused->spread_m},
                    {"observations", m.fused->observations}};
    }
    detections.push_back(std::move(j));
  }
  nlohmann::json line = {{"frame", report.frame},
                         {"stamp_s", report.stamp_s},
                         {"captured_unix_s", report.captured_unix_s},
                         {"latency_ms", latency_ms}};
  if (report.iTb) line["iTb"] = poseJson(*report.iTb);
  line["detections"] = std::move(detections);
  return line;
}

}  // namespace airground::live
