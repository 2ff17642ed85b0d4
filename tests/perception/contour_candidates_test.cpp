// The classic contour pass (contour_candidates.h): its outlines, one per physical outline.

#include "airground/perception/contour_candidates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "airground/perception/threshold_components.h"

namespace airground::perception {
namespace {

// What findContourCandidates keeps, the way it first kept it: every window's quads, largest
// first, each compared with every outline kept before it.
std::vector<MarkerCandidate> keptComparingEveryPair(const cv::Mat& grey, const ContourCandidateParams& params) {
  std::vector<MarkerCandidate> all;
  for (const int window : contourThresholdWindows(params)) {
    const std::vector<MarkerCandidate> quads =
        quadOutlines(thresholdDarkAdaptive(grey, window, params.threshold_offset), grey.size(), params);
    all.insert(all.end(), quads.begin(), quads.end());
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const MarkerCandidate& l, const MarkerCandidate& r) { return l.side_px > r.side_px; });
  std::vector<MarkerCandidate> kept;
  for (const MarkerCandidate& c : all) {
    bool seen = false;
    for (const MarkerCandidate& k : kept) {
      double best = 1e30;
      for (int shift = 0; shift < 4; ++shift) {
        double sum = 0.0;
        for (int i = 0; i < 4; ++i) sum += cv::norm(c.corners[i] - k.corners[(i + shift) % 4]);
        best = std::min(best, sum / 4.0);
      }
      seen = seen || best < params.same_outline_rate * 4.0 * c.side_px;
    }
    if (!seen) kept.push_back(c);
  }
  return kept;
}

void expectSameOutlines(const std::vector<MarkerCandidate>& a, const std::vector<MarkerCandidate>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].corners, b[i].corners) << "outline " << i;
    EXPECT_EQ(a[i].side_px, b[i].side_px) << "outline " << i;
  }
}

// A 128×97 image of the grey levels 48, 1, 0 repeated along the rows: thousands of tiny
// quads at every threshold. The detector fuzz target found it; comparing every pair of
// outlines made it cost 0.8 s (and cv::aruco::detectMarkers, which does, 2.9 s).
cv::Mat threePixelPeriod() {
  cv::Mat grey(97, 128, CV_8U);
  const unsigned char period[3] = {48, 1, 0};
  for (int i = 0; i < static_cast<int>(grey.total()); ++i) grey.data[i] = period[i % 3];
  return grey;
}

TEST(FindContourCandidates, KeepsWhatComparingEveryPairOfOutlinesKeeps) {
  const ContourCandidateParams params;
  // Markers with their outlines found at all three windows, and a texture of many quads.
  cv::Mat scene(240, 320, CV_8U, cv::Scalar(200));
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  for (int k = 0; k < 6; ++k) {
    cv::Mat marker;
    dict->drawMarker(k, 24 + 6 * k, marker, 1);
    marker.copyTo(scene(cv::Rect(5 + 52 * k, 20 + 20 * (k % 3), marker.cols, marker.rows)));
  }
  cv::RNG rng(7);
  for (int k = 0; k < 300; ++k) {
    const cv::Point p(rng.uniform(0, 320), rng.uniform(140, 240));
    cv::rectangle(scene, p, p + cv::Point(rng.uniform(3, 12), rng.uniform(3, 12)), cv::Scalar(rng.uniform(0, 120)), cv::FILLED);
  }
  for (const cv::Mat& grey : {scene, threePixelPeriod()}) {
    const std::vector<MarkerCandidate> kept = findContourCandidates(grey, params);
    EXPECT_GT(kept.size(), 6u);
    expectSameOutlines(kept, keptComparingEveryPair(grey, params));
  }
}

TEST(FindContourCandidates, KeepsOneOutlineOfAMarkerSeenByEveryWindow) {
  cv::Mat grey(200, 200, CV_8U, cv::Scalar(210));
  cv::Mat marker;
  cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50)->drawMarker(3, 90, marker, 1);
  marker.copyTo(grey(cv::Rect(55, 55, 90, 90)));
  const std::vector<MarkerCandidate> kept = findContourCandidates(grey, ContourCandidateParams{});
  const auto outer = std::count_if(kept.begin(), kept.end(), [](const MarkerCandidate& c) { return c.side_px > 80.0; });
  EXPECT_EQ(outer, 1);
}

}  // namespace
}  // namespace airground::perception
