#include "airground/live/marker_frame_processor.h"

#include <utility>

#include "airground/perception/frames.h"

namespace airground::live {

MarkerFrameProcessor::MarkerFrameProcessor(perception::MarkerLocalizer localizer, BodyPoseSource* poses,
                                           std::optional<double> camera_height_m)
    : localizer_(std::move(localizer)), poses_(poses), camera_height_m_(camera_height_m) {}

FrameReport MarkerFrameProcessor::process(const Frame& frame) {
  FrameReport report;
  report.frame = frame.index;
  report.stamp_s = frame.stamp_s;
  report.captured_unix_s = frame.captured_unix_s;
  perception::FrameContext context;
  context.camera_height_m = camera_height_m_;
  if (poses_ && localizer_.params().bTc) report.iTb = context.iTb = poses_->poseAt(frame.stamp_s);
  std::vector<perception::LocalizedMarker> located = localizer_.localize(frame.image, context);
  report.markers.reserve(located.size());
  for (perception::LocalizedMarker& l : located) {
    MarkerReport m;
    if (l.iTm) {
      m.iTm = l.iTm;
      m.fused = fusion_.add(l.detection.id, l.observation());
    }
    m.detection = std::move(l.detection);
    report.markers.push_back(std::move(m));
  }
  return report;
}

nlohmann::json poseJson(const vpHomogeneousMatrix& T) {
  const perception::Quaternion q = perception::quaternionOf(T.getRotationMatrix());
  const vpTranslationVector t = T.getTranslationVector();
  return {{"t", {t[0], t[1], t[2]}}, {"q", {q.w, q.x, q.y, q.z}}};
}

nlohmann::json toJson(const FrameReport& report, double latency_ms) {
  nlohmann::json detections = nlohmann::json::array();
  for (const MarkerReport& m : report.markers) {
    const perception::MarkerDetection& d = m.detection;
    nlohmann::json corners = nlohmann::json::array();
    for (const vpImagePoint& c : d.corners) corners.push_back({c.get_u(), c.get_v()});
    nlohmann::json j = {{"id", d.id}, {"corners", corners}, {"bit_errors", d.bit_errors}};
    if (d.corner_confidence) j["corner_confidence"] = d.cornerConfidenceRounded();
    if (d.cMo) {
      j["cTm"] = poseJson(*d.cMo);
      j["reprojection_error_px"] = d.reprojection_error_px;
      j["ambiguous"] = d.ambiguous;
    }
    if (m.iTm) j["iTm"] = poseJson(*m.iTm);
    if (m.fused) {
      const Eigen::Vector3d& p = m.fused->position;
      j["fused"] = {{"position", {p.x(), p.y(), p.z()}},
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
