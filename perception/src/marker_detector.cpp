#include "airground/perception/marker_detector.h"

#include <string>

namespace airground::perception {

bool MarkerDetector::detect(const vpImage<unsigned char>& I) {
  detections_ = detectMarkers(I);
  m_polygon.clear();
  m_message.clear();
  for (const MarkerDetection& d : detections_) {
    m_polygon.emplace_back(d.corners.begin(), d.corners.end());
    m_message.push_back("id " + std::to_string(d.id));
  }
  m_nb_objects = detections_.size();
  return !detections_.empty();
}

}  // namespace airground::perception
