#include "airground/perception/floor_view.h"

#include <algorithm>
#include <cmath>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpRotationMatrix.h>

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
  // The floor's two axes in C.
  const vpRotationMatrix cRi = iTc.getRotationMatrix().t();
  const vpColVector e1 = vpColVector(cRi * vpColVector{1.0, 0.0, 0.0});
  const vpColVector e2 = vpColVector(cRi * vpColVector{0.0, 1.0, 0.0});
  double lo = 0.0, hi = 0.0;
  bool seen = false;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double u = (image.width - 1) * static_cast<double>(j) / (kGrid - 1);
      const double v = (image.height - 1) * static_cast<double>(i) / (kGrid - 1);
      const std::optional<double> depth = floorDepthAt(cam, iTc, u, v, floor_z);
      if (!depth) continue;
      double x = 0.0, y = 0.0;
      vpPixelMeterConversion::convertPoint(cam, u, v, x, y);
      // The pixel motion of a floor point moved by e in C, at depth Z: the projection's
      // Jacobian, (px (e_x − x e_z), py (e_y − y e_z)) / Z. M = [J e1, J e2] maps a floor
      // displacement to the image.
      const double Z = *depth;
      const double m1u = cam.get_px() * (e1[0] - x * e1[2]) / Z, m1v = cam.get_py() * (e1[1] - y * e1[2]) / Z;
      const double m2u = cam.get_px() * (e2[0] - x * e2[2]) / Z, m2v = cam.get_py() * (e2[1] - y * e2[2]) / Z;
      // M's singular values σ1 ≥ σ2 from σ1² + σ2² = ‖M‖²_F and σ1·σ2 = |det M|. A square
      // of side d turned by any angle has a mean side between d(σ1 + σ2)/2 (turned along
      // M's singular vectors) and d·√((σ1² + σ2²)/2) (turned 45° from them).
      const double frobenius2 = m1u * m1u + m1v * m1v + m2u * m2u + m2v * m2v;
      const double det = std::abs(m1u * m2v - m1v * m2u);
      const double smallest = marker_side_m * 0.5 * std::sqrt(frobenius2 + 2.0 * det);
      const double largest = marker_side_m * std::sqrt(0.5 * frobenius2);
      lo = seen ? std::min(lo, smallest) : smallest;
      hi = seen ? std::max(hi, largest) : largest;
      seen = true;
    }
  if (!seen) return std::nullopt;
  return MarkerSideRange{lo, hi};
}

}  // namespace airground::perception
