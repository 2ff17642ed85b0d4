#pragma once
// Sub-pixel sampling of grey images, shared by the decoder and the corner refiner.

#include <algorithm>

#include <opencv2/core.hpp>

namespace airground::perception {

/// Bilinear interpolation of a CV_8U image at (x, y), the centre of pixel (0,0) at (0,0);
/// false (value untouched) outside the image's pixel centres.
inline bool sampleBilinear(const cv::Mat& grey, double x, double y, double& value) {
  if (!(x >= 0.0 && y >= 0.0 && x <= grey.cols - 1.0 && y <= grey.rows - 1.0)) return false;
  const int x0 = std::min(static_cast<int>(x), grey.cols - 2);
  const int y0 = std::min(static_cast<int>(y), grey.rows - 2);
  const double fx = x - x0;
  const double fy = y - y0;
  const unsigned char* r0 = grey.ptr<unsigned char>(y0) + x0;
  const unsigned char* r1 = grey.ptr<unsigned char>(y0 + 1) + x0;
  value = (1.0 - fy) * ((1.0 - fx) * r0[0] + fx * r0[1]) + fy * ((1.0 - fx) * r1[0] + fx * r1[1]);
  return true;
}

}  // namespace airground::perception
