#include "detection_matching.h"

#include <cmath>

namespace airground::perception::test {

double DetectionScore::cornerRms() const {
  return corner_count ? std::sqrt(corner_sq_sum / corner_count) : 0.0;
}

void scoreFrame(const Scene& scene, const std::vector<MarkerDetection>& detections,
                DetectionScore& score) {
  std::vector<bool> found(scene.markers.size(), false);
  for (const MarkerDetection& d : detections) {
    cv::Point2d centre(0, 0);
    for (const vpImagePoint& p : d.corners) centre += cv::Point2d(p.get_u(), p.get_v()) / 4.0;
    bool matched = false;
    for (size_t k = 0; k < scene.markers.size() && !matched; ++k) {
      const SceneMarker& m = scene.markers[k];
      cv::Point2d truth_centre(0, 0);
      for (const cv::Point2f& p : m.corners) truth_centre += cv::Point2d(p) / 4.0;
      if (m.id != d.id || cv::norm(centre - truth_centre) > 0.5 * m.side_px || found[k]) continue;
      matched = true;
      found[k] = true;
      for (int i = 0; i < 4; ++i) {
        const double du = d.corners[i].get_u() - m.corners[i].x;
        const double dv = d.corners[i].get_v() - m.corners[i].y;
        score.corner_sq_sum += du * du + dv * dv;
        ++score.corner_count;
      }
    }
    if (!matched) ++score.wrong;
  }
  for (size_t k = 0; k < scene.markers.size(); ++k) {
    if (scene.markers[k].perturbed) {
      ++score.perturbed_markers;
      score.perturbed_found += found[k] ? 1 : 0;
    } else {
      ++score.clean_markers;
      score.clean_found += found[k] ? 1 : 0;
    }
  }
}

}  // namespace airground::perception::test
