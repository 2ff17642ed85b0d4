#include "airground/render/scene.h"

#include <cmath>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpTranslationVector.h>

#include "airground/render/ground_truth.h"

namespace airground::render {

vpHomogeneousMatrix SceneMarker::iTm() const {
  const vpHomogeneousMatrix flat_pose(vpTranslationVector(x, y, z), vpRotationMatrix(vpRxyzVector(0.0, 0.0, yaw)));
  if (tilt == 0.0) return flat_pose;
  // The tilt about the in-plane axis (cos a, sin a, 0) of M: Rz(a)·Rx(tilt)·Rz(−a).
  const vpRotationMatrix axis(vpRxyzVector(0.0, 0.0, tilt_axis));
  const vpRotationMatrix turn = axis * vpRotationMatrix(vpRxyzVector(tilt, 0.0, 0.0)) * axis.inverse();
  return flat_pose * vpHomogeneousMatrix(vpTranslationVector(0.0, 0.0, 0.0), turn);
}

double paperRestingHeight(double tilt, double tilt_axis, double half_side_m) {
  return std::sin(std::abs(tilt)) * half_side_m * (std::abs(std::cos(tilt_axis)) + std::abs(std::sin(tilt_axis)));
}

double SceneMarker::restingHeight() const { return paperRestingHeight(tilt, tilt_axis, paperHalfSideM()); }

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
