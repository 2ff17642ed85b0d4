#include "airground/perception/marker_decoder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "airground/perception/quad_fit.h"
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
  const double f = cellSampleFraction(quadMeanSide(corners), cells, params);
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

cv::Mat sharpenCellMeans(const cv::Mat& means, double strength) {
  cv::Mat sharp(means.size(), CV_64F);
  for (int r = 0; r < means.rows; ++r) {
    for (int c = 0; c < means.cols; ++c) {
      double sum = 0.0;
      int n = 0;
      if (r > 0) sum += means.at<double>(r - 1, c), ++n;
      if (r + 1 < means.rows) sum += means.at<double>(r + 1, c), ++n;
      if (c > 0) sum += means.at<double>(r, c - 1), ++n;
      if (c + 1 < means.cols) sum += means.at<double>(r, c + 1), ++n;
      const double m = means.at<double>(r, c);
      sharp.at<double>(r, c) = n == 0 ? m : m + strength * (m - sum / n);
    }
  }
  return sharp;
}

CellBlurFit fitCellBlur(const cv::Mat& means, const cv::Mat& bits) {
  const int rows = means.rows, cols = means.cols;
  auto bit = [&](int r, int c) {
    return r < 0 || c < 0 || r >= rows || c >= cols ? 1.0 : static_cast<double>(bits.at<unsigned char>(r, c) != 0);
  };
  // The model's regressors at a cell: 1, b, n̄ − b; the unknowns offset, contrast, contrast·w.
  auto regressors = [&](int r, int c) {
    const double b = bit(r, c);
    const double neighbours = 0.25 * (bit(r - 1, c) + bit(r + 1, c) + bit(r, c - 1) + bit(r, c + 1));
    return cv::Vec3d(1.0, b, neighbours - b);
  };
  cv::Matx33d AtA = cv::Matx33d::zeros();  // normal equations
  cv::Vec3d Aty(0.0, 0.0, 0.0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const cv::Vec3d a = regressors(r, c);
      AtA += a * a.t();
      Aty += means.at<double>(r, c) * a;
    }
  }
  CellBlurFit fit;
  cv::Vec3d x;
  if (!cv::solve(AtA, Aty, x, cv::DECOMP_SVD)) return fit;
  fit.offset = x[0];
  fit.contrast = x[1];
  fit.mixing = x[1] != 0.0 ? x[2] / x[1] : 0.0;
  double square_sum = 0.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double e = x.dot(regressors(r, c)) - means.at<double>(r, c);
      square_sum += e * e;
    }
  }
  fit.residual = fit.contrast > 0.0 ? std::sqrt(square_sum / (rows * cols)) / fit.contrast
                                    : std::numeric_limits<double>::infinity();
  return fit;
}

namespace {

/// The cells above `threshold` as 1 (white, OpenCV's convention), the others 0.
cv::Mat cellBits(const cv::Mat& means, double threshold) {
  cv::Mat bits(means.size(), CV_8U);
  for (int r = 0; r < means.rows; ++r)
    for (int c = 0; c < means.cols; ++c) bits.at<unsigned char>(r, c) = means.at<double>(r, c) > threshold ? 1 : 0;
  return bits;
}

/// The border check and the dictionary match of a bit matrix.
std::optional<DecodedMarker> identifyBits(const cv::Mat& bits, const std::array<cv::Point2f, 4>& corners,
                                          const cv::aruco::Dictionary& dictionary,
                                          const MarkerDecoderParams& params) {
  const int border = params.border_bits;
  const int cells = bits.rows;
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
  // The code as read: the dictionary's bits of the id in the rotation nearest the inner
  // bits (the one identify() matched), inside a black border.
  cv::Mat code = cv::aruco::Dictionary::getBitsFromByteList(
      dictionary.bytesList.rowRange(marker.id, marker.id + 1), dictionary.markerSize);
  cv::Mat nearest = code.clone();
  double nearest_distance = cv::norm(code, inner, cv::NORM_HAMMING);
  for (int turn = 1; turn < 4; ++turn) {
    cv::Mat turned;
    cv::rotate(code, turned, cv::ROTATE_90_CLOCKWISE);
    code = turned;
    const double distance = cv::norm(code, inner, cv::NORM_HAMMING);
    if (distance < nearest_distance) nearest_distance = distance, nearest = code;
  }
  marker.bits = cv::Mat::zeros(cells, cells, CV_8U);
  nearest.copyTo(marker.bits(cv::Rect(border, border, dictionary.markerSize, dictionary.markerSize)));
  // identify() reports the rotation r of the code as read; the marker's top-left is then
  // the candidate's corner (4 - r) % 4, as in cv::aruco::detectMarkers.
  for (int i = 0; i < 4; ++i) marker.corners[i] = corners[(i + 4 - marker.rotation) % 4];
  return marker;
}

}  // namespace

std::optional<DecodedMarker> decodeMarker(const cv::Mat& grey,
                                          const std::array<cv::Point2f, 4>& corners,
                                          const cv::aruco::Dictionary& dictionary,
                                          const MarkerDecoderParams& params) {
  const int cells = dictionary.markerSize + 2 * params.border_bits;
  const cv::Mat means = sampleCellMeans(grey, corners, cells, params);
  if (means.empty()) return std::nullopt;

  const double threshold = otsuThreshold(means);
  const cv::Mat bits = cellBits(means, threshold);
  const int bright_count = cv::countNonZero(bits);
  const int dark_count = cells * cells - bright_count;
  if (bright_count == 0 || dark_count == 0) return std::nullopt;
  double bright_total = 0.0, dark_total = 0.0;
  for (int r = 0; r < cells; ++r)
    for (int c = 0; c < cells; ++c) (bits.at<unsigned char>(r, c) ? bright_total : dark_total) += means.at<double>(r, c);
  const double contrast = bright_total / bright_count - dark_total / dark_count;
  if (contrast < params.min_cell_contrast) return std::nullopt;
  if (contrast < params.full_cell_contrast &&
      otsuSeparability(means, threshold) < params.min_low_contrast_separability) {
    return std::nullopt;
  }
  if (auto marker = identifyBits(bits, corners, dictionary, params)) return marker;

  // The contrast checks above stand on the means as sampled; sharpening only moves cells
  // that blur brought across the threshold.
  if (!(quadMeanSide(corners) / cells < params.sharpen_below_module_px)) return std::nullopt;
  const cv::Mat sharp = sharpenCellMeans(means, params.sharpen_strength);
  const cv::Mat sharp_bits = cellBits(sharp, otsuThreshold(sharp));
  const int sharp_bright = cv::countNonZero(sharp_bits);
  if (sharp_bright == 0 || sharp_bright == cells * cells) return std::nullopt;
  auto marker = identifyBits(sharp_bits, corners, dictionary, params);
  if (!marker) return std::nullopt;
  const CellBlurFit fit = fitCellBlur(means, marker->bits);
  if (!(fit.mixing >= params.min_sharpened_mixing && fit.residual <= params.max_sharpened_fit_residual)) {
    return std::nullopt;
  }
  marker->sharpened = true;
  return marker;
}

}  // namespace airground::perception
