#include "airground/perception/robust_marker_detector.h"

#include "airground/perception/detection_debug.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>

namespace airground::perception {
namespace {

constexpr double kFocalPx = 256.0;
constexpr double kMarkerSideM = 0.10;
constexpr double kAltitudeM = 1.0;  // a = 25.6 px

RobustMarkerDetectorParams defaultParams() {
  RobustMarkerDetectorParams p;
  p.dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  p.marker_side_m = kMarkerSideM;
  p.focal_px = kFocalPx;
  p.altitude_m = kAltitudeM;
  return p;
}

struct Fig6Frame {
  cv::Mat image;
  std::array<cv::Point2f, 4> corners;  // true outline, TL TR BR BL of the marker
};

// Paper Fig. 6: a marker with a white margin of 1.5 modules on a textured floor, with a
// dark curved stroke on each side that crosses the margin and touches the black border;
// slightly rotated and tilted, blurred, noisy. Without `strokes`, the same marker clean.
Fig6Frame renderFig6Marker(int id, std::uint64_t seed, bool strokes = true) {
  constexpr int kScale = 8;       // drawn at 8x, then area-averaged
  constexpr int kModule = 4 * kScale;  // 4.27 px modules at the end: a ≈ 25.6 px
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  cv::Mat floor(240 * kScale, 320 * kScale, CV_8U);
  cv::Mat coarse(12, 16, CV_8U);
  for (auto it = coarse.begin<unsigned char>(); it != coarse.end<unsigned char>(); ++it)
    *it = static_cast<unsigned char>(110 + 80 * unit(rng));
  cv::resize(coarse, floor, floor.size(), 0, 0, cv::INTER_CUBIC);

  // The marker sheet: 6 modules of code and border, 1.5 modules of margin each side.
  const int code_px = 6 * kModule;
  const int margin_px = 3 * kModule / 2;
  cv::Mat sheet(code_px + 2 * margin_px, code_px + 2 * margin_px, CV_8U, cv::Scalar(235));
  cv::Mat code;
  dict->drawMarker(id, code_px, code, 1);
  code.copyTo(sheet(cv::Rect(margin_px, margin_px, code_px, code_px)));
  // One stroke per side: from the border out through the margin, curving, 0.6 module thick.
  const cv::Point2f c(sheet.cols / 2.0f, sheet.rows / 2.0f);
  for (int side = 0; side < (strokes ? 4 : 0); ++side) {
    const double angle = side * CV_PI / 2;
    const cv::Point2f out(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
    const cv::Point2f along(-out.y, out.x);
    const float h = code_px / 2.0f;
    const float shift = static_cast<float>((unit(rng) - 0.5) * code_px * 0.6);
    std::vector<cv::Point> curve;
    for (int i = 0; i <= 20; ++i) {
      const float u = i / 20.0f;
      const float r = h - 0.3f * kModule + u * (margin_px + 0.3f * kModule);
      const float bend = static_cast<float>(kModule * 1.2 * std::sin(u * CV_PI));
      const cv::Point2f p = c + out * r + along * (shift + bend);
      curve.emplace_back(cvRound(p.x), cvRound(p.y));
    }
    cv::polylines(sheet, curve, false, cv::Scalar(25), static_cast<int>(0.6 * kModule), cv::LINE_AA);
  }

  // Place the sheet: rotated by 20°, a slight perspective tilt, centred at (160, 120).
  const cv::Point2f sheet_corners[4] = {{-0.5f, -0.5f},
                                        {sheet.cols - 0.5f, -0.5f},
                                        {sheet.cols - 0.5f, sheet.rows - 0.5f},
                                        {-0.5f, sheet.rows - 0.5f}};
  const double rot = 20.0 * CV_PI / 180.0;
  const double half = sheet.cols / 2.0;
  const double stretch[4] = {1.00, 1.02, 1.03, 0.99};  // a few degrees of tilt
  cv::Point2f placed[4];
  for (int i = 0; i < 4; ++i) {
    const double x = (sheet_corners[i].x + 0.5 - half) * stretch[i], y = (sheet_corners[i].y + 0.5 - half) * stretch[i];
    // High-res coordinate of output point (u, v) is 8u + 3.5.
    placed[i] = cv::Point2f(static_cast<float>(160 * kScale + 3.5 + x * std::cos(rot) - y * std::sin(rot)),
                            static_cast<float>(120 * kScale + 3.5 + x * std::sin(rot) + y * std::cos(rot)));
  }
  const cv::Mat H = cv::getPerspectiveTransform(sheet_corners, placed);
  cv::Mat warped, mask;
  cv::warpPerspective(sheet, warped, H, floor.size(), cv::INTER_LINEAR);
  cv::warpPerspective(cv::Mat(sheet.size(), CV_8U, cv::Scalar(255)), mask, H, floor.size(), cv::INTER_NEAREST);
  warped.copyTo(floor, mask);

  Fig6Frame frame;
  cv::resize(floor, frame.image, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(frame.image, frame.image, cv::Size(0, 0), 0.7);
  cv::Mat noise(frame.image.size(), CV_16S);
  cv::theRNG().state = seed;  // cv::randn draws from OpenCV's generator: seed it
  cv::randn(noise, 0, 3);
  cv::Mat noisy;
  frame.image.convertTo(noisy, CV_16S);
  noisy += noise;
  noisy.convertTo(frame.image, CV_8U);

  // The marker's outline in the sheet, through H, back to output pixels.
  const float m0 = margin_px - 0.5f, m1 = margin_px + code_px - 0.5f;
  std::vector<cv::Point2f> outline{{m0, m0}, {m1, m0}, {m1, m1}, {m0, m1}}, projected;
  cv::perspectiveTransform(outline, projected, H);
  for (int i = 0; i < 4; ++i)
    frame.corners[i] = (projected[i] - cv::Point2f(3.5f, 3.5f)) / static_cast<float>(kScale);
  return frame;
}

double cornerError(const MarkerDetection& d, const std::array<cv::Point2f, 4>& truth) {
  double worst = 0;
  for (int i = 0; i < 4; ++i)
    worst = std::max(worst, std::hypot(d.corners[i].get_u() - truth[i].x, d.corners[i].get_v() - truth[i].y));
  return worst;
}

TEST(RobustMarkerDetector, FindsAMarkerWithStrokesInItsMarginThatOpenCvMisses) {
  const Fig6Frame frame = renderFig6Marker(13, 2);
  const RobustMarkerDetector detector(defaultParams());
  const std::vector<MarkerDetection> found = detector.detectOnGrey(frame.image);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, 13);
  EXPECT_LT(cornerError(found[0], frame.corners), 0.5);

  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(frame.image, defaultParams().dictionary, corners, ids);
  EXPECT_TRUE(ids.empty());
}

/// The defaults with no altitude, searching sides of 12-120 px.
RobustMarkerDetectorParams sideRangeParams() {
  RobustMarkerDetectorParams params = defaultParams();
  params.altitude_m.reset();
  params.side_range_px = {12.0, 120.0};
  return params;
}

TEST(RobustMarkerDetector, FindsMarkersWhenOnlyASideRangeIsKnown) {
  const Fig6Frame frame = renderFig6Marker(7, 3);
  const RobustMarkerDetectorParams params = sideRangeParams();
  const RobustMarkerDetector detector(params);
  const std::vector<MarkerDetection> found = detector.detectOnGrey(frame.image);
  ASSERT_EQ(found.size(), 1u);  // found at one scale or more, reported once
  EXPECT_EQ(found[0].id, 7);
}

TEST(RobustMarkerDetector, RecordsItsStagesWhenAskedAndDetectsTheSame) {
  const Fig6Frame frame = renderFig6Marker(7, 3);
  const RobustMarkerDetectorParams params = sideRangeParams();
  const RobustMarkerDetector detector(params);
  const std::vector<MarkerDetection> quiet = detector.detectOnGrey(frame.image);
  RobustDetectionDebug debug;
  const std::vector<MarkerDetection> recorded = detector.detectOnGrey(frame.image, &debug);
  ASSERT_EQ(recorded.size(), quiet.size());
  for (size_t k = 0; k < quiet.size(); ++k) {
    EXPECT_EQ(recorded[k].id, quiet[k].id);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(recorded[k].corners[i], quiet[k].corners[i]);
  }
  ASSERT_EQ(debug.detections.size(), quiet.size());
  const std::vector<SearchOctave> octaves = searchOctaves({12.0, 120.0}, params.octave_ratio);
  ASSERT_EQ(debug.octaves.size(), octaves.size());
  for (size_t k = 0; k < octaves.size(); ++k) {
    EXPECT_EQ(debug.octaves[k].factor, octaves[k].factor);
    EXPECT_EQ(debug.octaves[k].grey.cols, (frame.image.cols + octaves[k].factor - 1) / octaves[k].factor);
  }
  EXPECT_FALSE(debug.octaves[0].candidates.dark.empty());
  int decoded = 0;
  for (const DecodeRecord& d : debug.decodes) decoded += d.outcome == "decoded" && d.id == 7 ? 1 : 0;
  EXPECT_GE(decoded, 1);
}

TEST(RobustMarkerDetector, FindsAMarkerInsideADarkSquareFrameThatIsNoMarker) {
  // A dark square frame the size of a large marker, with a small marker and its white
  // margin inside: the frame's outline is a clean quad that does not decode, so what lies
  // inside it is still searched.
  cv::Mat grey(200, 240, CV_8U, cv::Scalar(170));
  cv::rectangle(grey, cv::Rect(60, 40, 110, 110), cv::Scalar(35), cv::FILLED);
  cv::rectangle(grey, cv::Rect(72, 52, 86, 86), cv::Scalar(230), cv::FILLED);
  cv::Mat marker;
  defaultParams().dictionary->drawMarker(9, 42, marker, 1);
  marker.copyTo(grey(cv::Rect(94, 74, 42, 42)));
  cv::GaussianBlur(grey, grey, cv::Size(0, 0), 0.6);
  const RobustMarkerDetectorParams params = sideRangeParams();
  const std::vector<MarkerDetection> found = RobustMarkerDetector(params).detectOnGrey(grey);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, 9);
}

TEST(RobustMarkerDetector, DropsACleanMarkerTheImageBorderCuts) {
  // The border cuts 2 px off the black square's top: the outline runs along the border, a
  // clean quad that decodes, but whose top corners are 2 px off.
  cv::Mat canvas(260, 320, CV_8U, cv::Scalar(170));
  cv::Mat marker;
  defaultParams().dictionary->drawMarker(4, 30, marker, 1);
  cv::rectangle(canvas, cv::Rect(100, 0, 50, 60), cv::Scalar(230), cv::FILLED);
  marker.copyTo(canvas(cv::Rect(110, 10, 30, 30)));
  cv::GaussianBlur(canvas, canvas, cv::Size(0, 0), 0.6);
  RobustMarkerDetectorParams params = defaultParams();
  params.focal_px = 300.0;  // a = 30 px, the altitude known
  const RobustMarkerDetector detector(params);
  EXPECT_TRUE(detector.detectOnGrey(canvas(cv::Rect(0, 12, 320, 240)).clone()).empty());
  // The same marker with 4 px to the border is found.
  const std::vector<MarkerDetection> found = detector.detectOnGrey(canvas(cv::Rect(0, 6, 320, 240)).clone());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, 4);
}

TEST(RobustMarkerDetector, ReadsAMarkerWhoseCornerIsAPixelFromTheBorder) {
  // The clean Fig. 6 marker, rotated by 20°, the image cut on the left 0.3 to 1.3 px beyond
  // its leftmost corner: the marker is whole, its margin cut there. Both passes flag its
  // candidates as near the border (OpenCV's rule drops them); their corners refine on the
  // marker's own edges, and it reads.
  const Fig6Frame frame = renderFig6Marker(6, 3, false);
  float left = frame.corners[0].x;
  for (const cv::Point2f& c : frame.corners) left = std::min(left, c.x);
  const int x0 = static_cast<int>(std::floor(left - 0.3f));
  const cv::Mat cut = frame.image(cv::Rect(x0, 0, frame.image.cols - x0, frame.image.rows)).clone();
  std::array<cv::Point2f, 4> truth = frame.corners;
  for (cv::Point2f& c : truth) c.x -= static_cast<float>(x0);
  for (const bool size_known : {true, false}) {
    RobustMarkerDetectorParams params = defaultParams();
    if (!size_known) params.altitude_m.reset();
    const std::vector<MarkerDetection> found = RobustMarkerDetector(params).detectOnGrey(cut);
    ASSERT_EQ(found.size(), 1u) << (size_known ? "side known" : "side unknown");
    EXPECT_EQ(found[0].id, 6);
    EXPECT_LT(cornerError(found[0], truth), 0.3) << (size_known ? "side known" : "side unknown");
  }
}

TEST(RobustMarkerDetector, ReportsNothingOnAFloorWithoutMarkers) {
  cv::Mat floor(240, 320, CV_8U);
  cv::Mat coarse(12, 16, CV_8U);
  cv::theRNG().state = 5;
  cv::randu(coarse, 90, 200);
  cv::resize(coarse, floor, floor.size(), 0, 0, cv::INTER_CUBIC);
  for (int k = 0; k < 12; ++k) {  // dark squares and blobs the size of a marker
    const cv::Point c(25 + 25 * k, 60 + 10 * (k % 5));
    if (k % 2) cv::rectangle(floor, cv::Rect(c, cv::Size(24, 24)), cv::Scalar(30), cv::FILLED);
    else cv::circle(floor, c + cv::Point(0, 100), 12, cv::Scalar(30), cv::FILLED);
  }
  RobustMarkerDetectorParams params = defaultParams();
  params.altitude_m.reset();
  EXPECT_TRUE(RobustMarkerDetector(params).detectOnGrey(floor).empty());
}

TEST(RobustMarkerDetector, BehavesLikeAViSPDetector) {
  const Fig6Frame frame = renderFig6Marker(21, 4);
  vpImage<unsigned char> I;
  vpImageConvert::convert(frame.image, I);
  RobustMarkerDetector detector(defaultParams());
  ASSERT_TRUE(detector.detect(I));
  ASSERT_EQ(detector.getNbObjects(), 1u);
  EXPECT_EQ(detector.getMessage(0), "id 21");
  ASSERT_EQ(detector.getPolygon(0).size(), 4u);
  EXPECT_NEAR(detector.getPolygon(0)[0].get_u(), frame.corners[0].x, 0.5);
  EXPECT_NEAR(detector.getPolygon(0)[0].get_v(), frame.corners[0].y, 0.5);
  EXPECT_EQ(detector.detections().front().id, 21);
}

TEST(RobustMarkerDetector, CreateNamesTheBadParameter) {
  RobustMarkerDetectorParams no_dict = defaultParams();
  no_dict.dictionary.release();
  const auto a = RobustMarkerDetector::create(no_dict);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("dictionary"), std::string::npos);

  RobustMarkerDetectorParams bad_altitude = defaultParams();
  bad_altitude.altitude_m = -1.0;
  const auto b = RobustMarkerDetector::create(bad_altitude);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("altitude"), std::string::npos);

  RobustMarkerDetectorParams bad_range = defaultParams();
  bad_range.altitude_m.reset();
  bad_range.side_range_px = {40.0, 20.0};
  const auto c = RobustMarkerDetector::create(bad_range);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("range"), std::string::npos);

  RobustMarkerDetectorParams infinite_altitude = defaultParams();
  infinite_altitude.altitude_m = std::numeric_limits<double>::infinity();
  const auto d = RobustMarkerDetector::create(infinite_altitude);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("altitude"), std::string::npos);

  RobustMarkerDetectorParams nan_range = defaultParams();
  nan_range.altitude_m.reset();
  nan_range.side_range_px = {12.0, std::nan("")};
  const auto e = RobustMarkerDetector::create(nan_range);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("range"), std::string::npos);

  EXPECT_TRUE(RobustMarkerDetector::create(defaultParams()).ok());
}

TEST(SearchedSideRange, IsFocalTimesSideOverAltitudeWhenTheAltitudeIsKnown) {
  const MarkerSideRange r = searchedSideRange(defaultParams(), {320, 240});
  EXPECT_DOUBLE_EQ(r.min_px, 25.6);
  EXPECT_DOUBLE_EQ(r.max_px, 25.6);
}

TEST(SearchedSideRange, SidesGivenWithTheImageWinOverTheAltitudeAndTheRange) {
  RobustMarkerDetectorParams p = defaultParams();
  const MarkerSideRange given = searchedSideRange(p, cv::Size(320, 240), MarkerSideRange{40.0, 40.0});
  EXPECT_DOUBLE_EQ(given.min_px, 40.0);
  EXPECT_DOUBLE_EQ(given.max_px, 40.0);
  p.altitude_m.reset();
  p.side_range_px = MarkerSideRange{12.0, 120.0};
  EXPECT_DOUBLE_EQ(searchedSideRange(p, cv::Size(320, 240), MarkerSideRange{30.0, 50.0}).min_px, 30.0);
  EXPECT_DOUBLE_EQ(searchedSideRange(p, cv::Size(320, 240), MarkerSideRange{30.0, 50.0}).max_px, 50.0);
  // Sides that are no sides leave the parameters' range.
  for (const MarkerSideRange bad : {MarkerSideRange{0.0, 0.0}, MarkerSideRange{50.0, 30.0},
                                    MarkerSideRange{std::nan(""), 40.0}, MarkerSideRange{10.0, HUGE_VAL}})
    EXPECT_DOUBLE_EQ(searchedSideRange(p, cv::Size(320, 240), bad).max_px, 120.0);
}

TEST(SearchedSideRange, ARangeThatReachesAboveTenPixelsStartsThere) {
  RobustMarkerDetectorParams p = defaultParams();
  // The floor in view of strokes preset frame 177 (seed 1): [5.3, 23.3] px would be
  // searched as [5.3, 10.6] at full resolution and [10.6, 23.3] on the image halved.
  const MarkerSideRange floor = searchedSideRange(p, {320, 240}, MarkerSideRange{5.3, 23.3});
  EXPECT_DOUBLE_EQ(floor.min_px, kSmallestSearchedSidePx);
  EXPECT_DOUBLE_EQ(floor.max_px, 23.3);
  ASSERT_EQ(searchOctaves(floor, p.octave_ratio).size(), 1u);  // all at full resolution
  // A range or a side wholly below it is searched as asked.
  EXPECT_DOUBLE_EQ(searchedSideRange(p, {320, 240}, MarkerSideRange{6.0, 9.0}).min_px, 6.0);
  EXPECT_DOUBLE_EQ(searchedSideRange(p, {320, 240}, MarkerSideRange{8.0, 8.0}).min_px, 8.0);
  EXPECT_DOUBLE_EQ(searchedSideRange(p, {320, 240}, MarkerSideRange{6.0, 10.0}).min_px, 6.0);
  // The parameters' range too.
  p.altitude_m.reset();
  p.side_range_px = MarkerSideRange{4.0, 120.0};
  EXPECT_DOUBLE_EQ(searchedSideRange(p, {320, 240}).min_px, kSmallestSearchedSidePx);
  EXPECT_DOUBLE_EQ(searchedSideRange(p, {320, 240}).max_px, 120.0);
}

TEST(SearchedSideRange, FollowsTheImageWhenNothingTellsTheSize) {
  RobustMarkerDetectorParams p = defaultParams();
  p.altitude_m.reset();
  // From 10 px (or OpenCV's smallest perimeter, 3% of the larger side, over 4) to the smaller side.
  const MarkerSideRange small = searchedSideRange(p, {320, 240});
  EXPECT_DOUBLE_EQ(small.min_px, 10.0);
  EXPECT_DOUBLE_EQ(small.max_px, 240.0);
  const MarkerSideRange uhd = searchedSideRange(p, {3840, 2160});
  EXPECT_DOUBLE_EQ(uhd.min_px, 0.03 * 3840 / 4);
  EXPECT_DOUBLE_EQ(uhd.max_px, 2160.0);
  p.side_range_px = MarkerSideRange{12.0, 120.0};
  EXPECT_DOUBLE_EQ(searchedSideRange(p, {3840, 2160}).max_px, 120.0);
}

TEST(SearchOctaves, HalveTheImageOnceForEachDoublingOfTheSide) {
  const std::vector<SearchOctave> octaves = searchOctaves({10.0, 240.0}, 3.0);
  ASSERT_EQ(octaves.size(), 4u);  // 10-20, 20-40, 40-80, 80-240 (the last may span 3×)
  for (size_t k = 0; k < octaves.size(); ++k) {
    EXPECT_EQ(octaves[k].factor, 1 << k);
    EXPECT_DOUBLE_EQ(octaves[k].sides.min_px, 10.0 * (1 << k));
  }
  EXPECT_DOUBLE_EQ(octaves.back().sides.max_px, 240.0);
  // A single side is searched at full resolution.
  const std::vector<SearchOctave> one = searchOctaves({25.6, 25.6}, 3.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].factor, 1);
}

}  // namespace
}  // namespace airground::perception
