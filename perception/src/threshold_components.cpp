#include "airground/perception/threshold_components.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace airground::perception {

cv::Mat thresholdDarkAdaptive(const cv::Mat& grey, int window_px, double offset) {
  cv::Mat dark;
  const int delta = cvFloor(offset);  // what cv::adaptiveThreshold compares with, for THRESH_BINARY_INV
  if (grey.type() != CV_8UC1 || delta <= 0 || window_px < 3 || window_px % 2 == 0) {
    cv::adaptiveThreshold(grey, dark, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY_INV,
                          window_px, offset);
    return dark;
  }
  // cv::adaptiveThreshold (MEAN_C, THRESH_BINARY_INV): 255 where grey − mean ≤ −⌊offset⌋,
  // with mean its box filter (replicated border, rounded to 8 bits). With ⌊offset⌋ ≥ 1 that
  // is mean ⊖ grey ≥ ⌊offset⌋ (⊖ saturating at 0): the same image from two vectorised
  // passes instead of its per-pixel table lookup (a test checks them equal).
  cv::Mat mean, below;
  cv::boxFilter(grey, mean, CV_8U, cv::Size(window_px, window_px), cv::Point(-1, -1), true,
                cv::BORDER_REPLICATE | cv::BORDER_ISOLATED);
  cv::subtract(mean, grey, below);
  cv::threshold(below, dark, delta - 1, 255, cv::THRESH_BINARY);
  return dark;
}

cv::Rect DarkComponents::box(int label) const {
  const int* s = stats.ptr<int>(label);
  return {s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH], s[cv::CC_STAT_HEIGHT]};
}

int DarkComponents::area(int label) const { return stats.ptr<int>(label)[cv::CC_STAT_AREA]; }

DarkComponents labelDarkComponents(const cv::Mat& dark) {
  DarkComponents components;
  // cv::connectedComponentsWithStats gives the same, but its statistics cost five times
  // the labelling itself; one pass over the labels computes the boxes and areas. A label
  // comes in runs along a row: each run updates its label's statistics once, and the
  // background between runs is skipped eight pixels at a time on the binary image.
  const int n = cv::connectedComponents(dark, components.labels, 8, CV_32S);
  std::vector<int> x0(n, dark.cols), y0(n, dark.rows), x1(n, -1), y1(n, -1), area(n, 0);
  for (int r = 0; r < dark.rows; ++r) {
    const int* lab = components.labels.ptr<int>(r);
    const unsigned char* d = dark.ptr<unsigned char>(r);
    int c = 0;
    while (c < dark.cols) {
      std::uint64_t eight = 0;
      while (c + 8 <= dark.cols && (std::memcpy(&eight, d + c, 8), eight == 0)) c += 8;
      while (c < dark.cols && d[c] == 0) ++c;
      if (c == dark.cols) break;
      const int l = lab[c];  // a dark pixel: a label ≥ 1
      const int start = c;
      while (c < dark.cols && lab[c] == l) ++c;
      area[l] += c - start;
      x0[l] = std::min(x0[l], start);
      x1[l] = std::max(x1[l], c - 1);
      y0[l] = std::min(y0[l], r);
      y1[l] = r;
    }
  }
  components.stats = cv::Mat::zeros(n, cv::CC_STAT_MAX, CV_32S);
  for (int l = 1; l < n; ++l) {
    int* st = components.stats.ptr<int>(l);
    st[cv::CC_STAT_LEFT] = x0[l];
    st[cv::CC_STAT_TOP] = y0[l];
    st[cv::CC_STAT_WIDTH] = x1[l] - x0[l] + 1;
    st[cv::CC_STAT_HEIGHT] = y1[l] - y0[l] + 1;
    st[cv::CC_STAT_AREA] = area[l];
  }
  return components;
}

std::vector<int> selectComponentsOfMarkerSize(const DarkComponents& components,
                                              double min_area_px, double min_extent_px) {
  std::vector<int> selected;
  for (int label = 1; label < components.count(); ++label) {
    const cv::Rect box = components.box(label);
    if (components.area(label) >= min_area_px && box.width >= min_extent_px &&
        box.height >= min_extent_px) {
      selected.push_back(label);
    }
  }
  return selected;
}

}  // namespace airground::perception
