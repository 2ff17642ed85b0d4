#pragma once
// Sub-pixel sampling of grey images, shared by the decoder and the corner refiner.

#include <algorithm>

#include <opencv2/core.hpp>

namespace airground::perception {

/// True when (x, y) lies within the image's pixel centres (centre of pixel (0,0) at (0,0)).
inline bool insidePixelCentres(const cv::Mat& grey, const cv::Point2d& p) {
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= grey.cols - 1.0 && p.y <= grey.rows - 1.0;
}

/// Bilinear interpolation of a CV_8U image at (x, y), which must be inside its pixel
/// centres (insidePixelCentres).
inline double sampleBilinearInside(const cv::Mat& grey, double x, double y) {
  const int x0 = std::min(static_cast<int>(x), grey.cols - 2);
  const int y0 = std::min(static_cast<int>(y), grey.rows - 2);
  const double fx = x - x0;
  const double fy = y - y0;
  const unsigned char* r0 = grey.ptr<unsigned char>(y0) + x0;
  const unsigned char* r1 = r0 + grey.step[0];
  return (1.0 - fy) * ((1.0 - fx) * r0[0] + fx * r0[1]) + fy * ((1.0 - fx) * r1[0] + fx * r1[1]);
}

/// Bilinear interpolation of a CV_8U image at (x, y), the centre of pixel (0,0) at (0,0);
/// false (value untouched) outside the image's pixel centres.
inline bool sampleBilinear(const cv::Mat& grey, double x, double y, double& value) {
  if (!insidePixelCentres(grey, {x, y})) return false;
  value = sampleBilinearInside(grey, x, y);
  return true;
}

}  // namespace airground::perception
