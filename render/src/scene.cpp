#include "airground/render/scene.h"

#include <cmath>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpTranslationVector.h>

#include "airground/render/ground_truth.h"

namespace airground::render {

vpHomogeneousMatrix SceneMarker::iTm() const {
  return vpHomogeneousMatrix(vpTranslationVector(x, y, 0.0),
                             vpRotationMatrix(vpRxyzVector(0.0, 0.0, yaw)));
}

std::array<cv::Point3d, 4> markerCornersInMarkerFrame(double side_m) {
  const double h = 0.5 * side_m;
  return {cv::Point3d(-h, h, 0), cv::Point3d(h, h, 0), cv::Point3d(h, -h, 0),
          cv::Point3d(-h, -h, 0)};
}

bool MarkerTruth::has(const std::string& name) const {
  for (const std::string& p : perturbations)
    if (p == name) return true;
  return false;
}

}  // namespace airground::render
