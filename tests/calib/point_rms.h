#pragma once
// RMS distance between detected points and their truth, for the calib tests.

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace airground::calib {

inline double rmsDistance(const std::vector<cv::Point2f>& found, const std::vector<cv::Point2d>& truth) {
  double sum = 0.0;
  for (size_t k = 0; k < found.size(); ++k) {
    const cv::Point2d e = cv::Point2d(found[k]) - truth[k];
    sum += e.dot(e);
  }
  return std::sqrt(sum / static_cast<double>(found.size()));
}

}  // namespace airground::calib
