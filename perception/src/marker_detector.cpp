#include "airground/perception/marker_detector.h"

#include <string>

namespace airground::perception {

Status MarkerDetector::checkImage(unsigned width, unsigned height) const {
  if (width == 0 || height == 0)
    return makeError("an image of " + std::to_string(width) + "x" + std::to_string(height) + " pixels holds no marker");
  return okStatus();
}

bool MarkerDetector::detect(const vpImage<unsigned char>& I) {
  if (checkImage(I.getWidth(), I.getHeight())) detections_ = detectMarkers(I);
  else detections_.clear();
  return finishDetection();
}

bool MarkerDetector::detect(const vpImage<unsigned char>& I, std::optional<double> expected_side_px) {
  if (!expected_side_px) return detect(I);
  return detect(I, MarkerSideRange{*expected_side_px, *expected_side_px});
}

bool MarkerDetector::detect(const vpImage<unsigned char>& I, const MarkerSideRange& expected_sides_px) {
  if (checkImage(I.getWidth(), I.getHeight())) detections_ = detectMarkersOfSides(I, expected_sides_px);
  else detections_.clear();
  return finishDetection();
}

std::vector<MarkerDetection> MarkerDetector::detectMarkersOfSides(const vpImage<unsigned char>& I,
                                                                  const MarkerSideRange&) {
  return detectMarkers(I);
}

bool MarkerDetector::finishDetection() {
  if (pose_) addMarkerPoses(detections_, pose_->marker_side_m, pose_->camera, pose_->params);
  m_polygon.clear();
  m_message.clear();
  for (const MarkerDetection& d : detections_) {
    m_polygon.emplace_back(d.corners.begin(), d.corners.end());
    m_message.push_back("id " + std::to_string(d.id));
  }
  m_nb_objects = detections_.size();
  return !detections_.empty();
}

void MarkerDetector::setPoseEstimation(const CameraModel& camera, double marker_side_m,
                                       const MarkerPoseParams& params) {
  pose_ = PoseSetup{camera, marker_side_m, params};
}

}  // namespace airground::perception
