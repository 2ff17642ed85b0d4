#include "airground/perception/marker_decoder.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "image_sampling.h"

namespace airground::perception {

double cellSampleFraction(double mean_side_px, int cells, const MarkerDecoderParams& params) {
  const double f = std::max(0.0, params.cell_sample_fraction);
  if (!(params.cell_edge_margin_px > 0.0)) return f;
  const double module = mean_side_px / std::max(1, cells);
  // Samples span f·module about the centre: their edge is (1 - f)·module/2 from the cell's.
  return std::clamp(1.0 - 2.0 * params.cell_edge_margin_px / module, 0.0, f);
}

cv::Mat sampleCellMeans(const cv::Mat& grey, const std::array<cv::Point2f, 4>& corners,
                        int cells, const MarkerDecoderParams& params) {
  const cv::Point2f unit[4] = {{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}};
  const cv::Matx33d H(cv::getPerspectiveTransform(unit, corners.data()));
  double perimeter = 0.0;
  for (int i = 0; i < 4; ++i) perimeter += cv::norm(corners[(i + 1) % 4] - corners[i]);
  const double f = cellSampleFraction(perimeter / 4.0, cells, params);
  const int n = f > 0.0 ? std::max(1, params.samples_per_cell_axis) : 1;

  cv::Mat means(cells, cells, CV_64F);
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          // Sample offsets spread evenly over the central f×f part of the cell.
          const double du = n == 1 ? 0.0 : f * (static_cast<double>(j) / (n - 1) - 0.5);
          const double dv = n == 1 ? 0.0 : f * (static_cast<double>(i) / (n - 1) - 0.5);
          const double u = (c + 0.5 + du) / cells;
          const double v = (r + 0.5 + dv) / cells;
          const double w = H(2, 0) * u + H(2, 1) * v + H(2, 2);
          const double x = (H(0, 0) * u + H(0, 1) * v + H(0, 2)) / w;
          const double y = (H(1, 0) * u + H(1, 1) * v + H(1, 2)) / w;
          double value = 0.0;
          if (!sampleBilinear(grey, x, y, value)) return {};
          sum += value;
        }
      }
      means.at<double>(r, c) = sum / (n * n);
    }
  }
  return means;
}

double otsuThreshold(const cv::Mat& values) {
  std::vector<double> v(values.begin<double>(), values.end<double>());
  std::sort(v.begin(), v.end());
  const size_t count = v.size();
  if (count < 2) return count == 1 ? v[0] : 0.0;
  double total = 0.0;
  for (const double x : v) total += x;
  double below = 0.0;
  double best_variance = -1.0;
  double threshold = 0.5 * (v.front() + v.back());
  for (size_t k = 1; k < count; ++k) {  // classes v[0..k) and v[k..count)
    below += v[k - 1];
    const double w0 = static_cast<double>(k), w1 = static_cast<double>(count - k);
    const double m0 = below / w0, m1 = (total - below) / w1;
    const double variance = w0 * w1 * (m0 - m1) * (m0 - m1);  // between-class, unnormalised
    if (variance > best_variance) {
      best_variance = variance;
      threshold = 0.5 * (v[k - 1] + v[k]);
    }
  }
  return threshold;
}

double otsuSeparability(const cv::Mat& values, double threshold) {
  double sum = 0.0, square_sum = 0.0, above_sum = 0.0;
  int above = 0;
  const int n = static_cast<int>(values.total());
  for (auto it = values.begin<double>(); it != values.end<double>(); ++it) {
    sum += *it;
    square_sum += *it * *it;
    if (*it > threshold) above_sum += *it, ++above;
  }
  if (n == 0 || above == 0 || above == n) return 0.0;
  const double mean = sum / n;
  const double total_variance = square_sum / n - mean * mean;
  if (!(total_variance > 0.0)) return 0.0;
  const double w1 = static_cast<double>(above) / n, w0 = 1.0 - w1;
  const double m1 = above_sum / above, m0 = (sum - above_sum) / (n - above);
  return std::min(1.0, w0 * w1 * (m1 - m0) * (m1 - m0) / total_variance);
}

int countBorderErrors(const cv::Mat& bits, int border_bits) {
  int errors = 0;
  for (int r = 0; r < bits.rows; ++r) {
    for (int c = 0; c < bits.cols; ++c) {
      const bool in_border = r < border_bits || c < border_bits || r >= bits.rows - border_bits ||
                             c >= bits.cols - border_bits;
      if (in_border && bits.at<unsigned char>(r, c) != 0) ++errors;
    }
  }
  return errors;
}

std::optional<DecodedMarker> decodeMarker(const cv::Mat& grey,
                                          const std::array<cv::Point2f, 4>& corners,
                                          const cv::aruco::Dictionary& dictionary,
                                          const MarkerDecoderParams& params) {
  const int border = params.border_bits;
  const int cells = dictionary.markerSize + 2 * border;
  const cv::Mat means = sampleCellMeans(grey, corners, cells, params);
  if (means.empty()) return std::nullopt;

  const double threshold = otsuThreshold(means);
  double bright_sum = 0.0, dark_sum = 0.0;
  int bright_count = 0;
  cv::Mat bits(cells, cells, CV_8U);
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) {
      const double m = means.at<double>(r, c);
      const bool bright = m > threshold;
      bits.at<unsigned char>(r, c) = bright ? 1 : 0;  // OpenCV's convention: 1 = white
      (bright ? bright_sum : dark_sum) += m;
      bright_count += bright ? 1 : 0;
    }
  }
  const int dark_count = cells * cells - bright_count;
  if (bright_count == 0 || dark_count == 0) return std::nullopt;
  const double contrast = bright_sum / bright_count - dark_sum / dark_count;
  if (contrast < params.min_cell_contrast) return std::nullopt;
  if (contrast < params.full_cell_contrast &&
      otsuSeparability(means, threshold) < params.min_low_contrast_separability) {
    return std::nullopt;
  }

  const int border_cells = cells * cells - dictionary.markerSize * dictionary.markerSize;
  if (countBorderErrors(bits, border) > params.max_border_error_rate * border_cells) {
    return std::nullopt;
  }

  const cv::Mat inner =
      bits(cv::Rect(border, border, dictionary.markerSize, dictionary.markerSize)).clone();
  DecodedMarker marker;
  if (!dictionary.identify(inner, marker.id, marker.rotation, params.error_correction_rate)) {
    return std::nullopt;
  }
  marker.bit_errors = dictionary.getDistanceToId(inner, marker.id, true);
  // identify() reports the rotation r of the code as read; the marker's top-left is then
  // the candidate's corner (4 - r) % 4, as in cv::aruco::detectMarkers.
  for (int i = 0; i < 4; ++i) marker.corners[i] = corners[(i + 4 - marker.rotation) % 4];
  return marker;
}

}  // namespace airground::perception
