#include "airground/perception/floor_view.h"

#include <algorithm>
#include <cmath>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpPixelMeterConversion.h>

namespace airground::perception {

std::optional<double> floorDepthAt(const vpCameraParameters& cam, const vpHomogeneousMatrix& iTc, double u,
                                   double v, double floor_z) {
  // The pixel's ray in C, (x, y, 1) at depth 1 (undistorted when the camera has distortion).
  double x = 0.0, y = 0.0;
  vpPixelMeterConversion::convertPoint(cam, u, v, x, y);
  const vpColVector ray_c{x, y, 1.0};
  const vpColVector ray_i = vpColVector(iTc.getRotationMatrix() * ray_c);
  const double height = iTc[2][3] - floor_z;  // camera above the floor
  // The point at depth Z along the ray is c + Z·ray_i; it meets z = floor_z at Z = -h / ray_i.z.
  if (!(height > 0.0) || !(ray_i[2] < 0.0)) return std::nullopt;
  return height / -ray_i[2];
}

std::optional<MarkerSideRange> floorSideRange(const vpCameraParameters& cam, const vpHomogeneousMatrix& iTc,
                                              double marker_side_m, cv::Size image, double floor_z) {
  constexpr int kGrid = 9;
  double z_min = 0.0, z_max = 0.0;
  bool seen = false;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double u = (image.width - 1) * static_cast<double>(j) / (kGrid - 1);
      const double v = (image.height - 1) * static_cast<double>(i) / (kGrid - 1);
      const std::optional<double> z = floorDepthAt(cam, iTc, u, v, floor_z);
      if (!z) continue;
      z_min = seen ? std::min(z_min, *z) : *z;
      z_max = seen ? std::max(z_max, *z) : *z;
      seen = true;
    }
  if (!seen) return std::nullopt;
  const double f = 0.5 * (cam.get_px() + cam.get_py());
  return MarkerSideRange{f * marker_side_m / z_max, f * marker_side_m / z_min};
}

}  // namespace airground::perception
