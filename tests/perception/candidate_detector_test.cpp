#include "airground/perception/candidate_detector.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace airground::perception {
namespace {

// A 4x4 ArUco marker of side `side` px with a white margin, upright at `top_left`.
void drawMarkerAt(cv::Mat& image, int id, int side, cv::Point top_left) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat marker;
  dict->drawMarker(id, side, marker, 1);
  const int margin = side / 4;
  cv::rectangle(image, cv::Rect(top_left - cv::Point(margin, margin), cv::Size(side + 2 * margin, side + 2 * margin)),
                cv::Scalar(230), cv::FILLED);
  marker.copyTo(image(cv::Rect(top_left, cv::Size(side, side))));
}

constexpr double kFillAnyHole = 1e9;
// Holes of a 36 px marker (6 px modules) that fit its code area at any rotation.
constexpr double kCodeAreaHoles = (4 * 1.4142 + 1.0) * 6;

RobustCandidateParams paramsForSide(double a) {
  RobustCandidateParams params;
  params.side_px = {a, a};
  return params;
}

TEST(ExpectedMarkerSidePx, IsFocalTimesSideOverAltitude) {
  EXPECT_DOUBLE_EQ(expectedMarkerSidePx(256.0, 0.10, 1.0), 25.6);
  EXPECT_DOUBLE_EQ(expectedMarkerSidePx(500.0, 0.20, 2.0), 50.0);
}

TEST(ThresholdDarkAdaptive, MarksDarkPixelsOnly) {
  cv::Mat grey(40, 40, CV_8U, cv::Scalar(200));
  cv::rectangle(grey, cv::Rect(10, 10, 8, 8), cv::Scalar(40), cv::FILLED);
  const cv::Mat dark = thresholdDarkAdaptive(grey, 15, 7.0);
  EXPECT_EQ(dark.at<unsigned char>(12, 12), 255);
  EXPECT_EQ(dark.at<unsigned char>(30, 30), 0);
  EXPECT_EQ(cv::countNonZero(dark), 64);
}

TEST(ThresholdDarkAdaptive, IsOpenCvsAdaptiveThresholdPixelForPixel) {
  // Noise, a gradient and saturated regions (0 and 255 exercise the saturating
  // difference), and a real photo when the documentation package is there.
  cv::RNG rng(3);
  std::vector<cv::Mat> images;
  for (const cv::Size size : {cv::Size(320, 240), cv::Size(97, 61), cv::Size(5, 7)}) {
    cv::Mat grey(size, CV_8U);
    rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
    cv::Mat gradient(size, CV_8U);
    for (int r = 0; r < size.height; ++r)
      for (int c = 0; c < size.width; ++c) gradient.at<uchar>(r, c) = cv::saturate_cast<uchar>(c * 3 - 40 + (r % 7) * 20);
    images.push_back(grey);
    images.push_back(gradient);
  }
  const cv::Mat photo = cv::imread("/usr/share/doc/opencv-doc/opencv4/html/singlemarkersoriginal.jpg", cv::IMREAD_GRAYSCALE);
  if (!photo.empty()) images.push_back(photo);
  int compared = 0;
  for (const cv::Mat& grey : images)
    for (const int window : {3, 5, 15, 31})
      for (const double offset : {1.0, 7.0, 7.5, 20.0, 0.0, -3.0}) {
        cv::Mat reference;
        cv::adaptiveThreshold(grey, reference, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY_INV, window, offset);
        const cv::Mat dark = thresholdDarkAdaptive(grey, window, offset);
        ASSERT_EQ(dark.size(), reference.size());
        EXPECT_EQ(cv::countNonZero(dark != reference), 0) << grey.size() << " window " << window << " offset " << offset;
        ++compared;
      }
  EXPECT_GE(compared, 144);
}

TEST(LabelDarkComponents, GivesEachBlobItsBoxAndArea) {
  cv::Mat dark = cv::Mat::zeros(50, 50, CV_8U);
  cv::rectangle(dark, cv::Rect(2, 3, 10, 5), cv::Scalar(255), cv::FILLED);
  cv::rectangle(dark, cv::Rect(30, 30, 4, 4), cv::Scalar(255), cv::FILLED);
  const DarkComponents components = labelDarkComponents(dark);
  ASSERT_EQ(components.count(), 3);  // background + 2
  const int big = components.area(1) == 50 ? 1 : 2;
  EXPECT_EQ(components.box(big), cv::Rect(2, 3, 10, 5));
  EXPECT_EQ(components.area(3 - big), 16);
}


TEST(LabelDarkComponents, HasTheStatisticsOfConnectedComponentsWithStats) {
  // Random dark pixels at several densities (runs of every length, the eight-pixel skip
  // at and off its alignment, widths that are not multiples of eight), thresholded
  // texture, and a real photo when the documentation package is there.
  cv::RNG rng(11);
  std::vector<cv::Mat> images;
  for (const cv::Size size : {cv::Size(320, 240), cv::Size(97, 61), cv::Size(5, 7), cv::Size(1, 9), cv::Size(17, 1)}) {
    for (const int percent : {0, 3, 30, 70, 100}) {
      cv::Mat noise(size, CV_8U);
      rng.fill(noise, cv::RNG::UNIFORM, 0, 100);
      images.push_back(noise < percent);
    }
    cv::Mat grey(size, CV_8U);
    rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(grey, grey, cv::Size(5, 5), 1.5);
    images.push_back(thresholdDarkAdaptive(grey, 3, 2.0));
  }
  // A region of a larger image: rows that are not contiguous in memory.
  images.push_back(images[2](cv::Rect(3, 2, 50, 40)));  // 320×240 at 30%
  const cv::Mat photo = cv::imread("/usr/share/doc/opencv-doc/opencv4/html/singlemarkersoriginal.jpg", cv::IMREAD_GRAYSCALE);
  if (!photo.empty()) images.push_back(thresholdDarkAdaptive(photo, 15, 7.0));
  for (const cv::Mat& dark : images) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
    const DarkComponents components = labelDarkComponents(dark);
    ASSERT_EQ(components.count(), n) << dark.size();
    EXPECT_EQ(cv::countNonZero(components.labels != labels), 0) << dark.size();
    for (int l = 1; l < n; ++l) {
      EXPECT_EQ(components.box(l), cv::Rect(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                                            stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT)))
          << dark.size() << " label " << l;
      EXPECT_EQ(components.area(l), stats.at<int>(l, cv::CC_STAT_AREA)) << dark.size() << " label " << l;
    }
  }
}
TEST(SelectComponentsOfMarkerSize, DropsComponentsTooSmallToBeAMarker) {
  cv::Mat dark = cv::Mat::zeros(60, 60, CV_8U);
  cv::rectangle(dark, cv::Rect(2, 2, 20, 20), cv::Scalar(255), cv::FILLED);  // 400 px
  cv::rectangle(dark, cv::Rect(40, 40, 5, 5), cv::Scalar(255), cv::FILLED);  // small
  cv::rectangle(dark, cv::Rect(30, 2, 25, 3), cv::Scalar(255), cv::FILLED);  // thin line
  const DarkComponents components = labelDarkComponents(dark);
  const std::vector<int> kept = selectComponentsOfMarkerSize(components, 0.2 * 18 * 18, 18);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(components.box(kept[0]), cv::Rect(2, 2, 20, 20));
}

TEST(OddKernelSize, RoundsToTheNearestOddDiameter) {
  EXPECT_EQ(oddKernelSize(5.33), 5);
  EXPECT_EQ(oddKernelSize(2.67), 3);
  EXPECT_EQ(oddKernelSize(10.67), 11);
  EXPECT_EQ(oddKernelSize(0.4), 1);
}

TEST(CleanComponentMask, RemovesAThinStrokeTouchingTheSquare) {
  cv::Mat dark = cv::Mat::zeros(80, 80, CV_8U);
  cv::rectangle(dark, cv::Rect(20, 20, 30, 30), cv::Scalar(255), cv::FILLED);
  cv::line(dark, {35, 20}, {60, 2}, cv::Scalar(255), 2);  // 2 px stroke, module = 5 px
  const DarkComponents components = labelDarkComponents(dark);
  ASSERT_EQ(components.count(), 2);
  const ComponentMask mask = cleanComponentMask(components, 1, 11, 5, kFillAnyHole);
  const auto outlines = extractOutlines(mask);
  ASSERT_EQ(outlines.size(), 1u);
  const auto quad = approximateQuad(outlines[0], 0.12 * 30, 0.2 * 30, 5);
  ASSERT_TRUE(quad.has_value());
  EXPECT_TRUE(isMarkerQuad(*quad, 0.75 * 30, 1.25 * 30, 0.7));
}

TEST(CleanComponentMask, NeverMergesNeighbouringComponents) {
  cv::Mat dark = cv::Mat::zeros(80, 80, CV_8U);
  cv::rectangle(dark, cv::Rect(10, 10, 25, 25), cv::Scalar(255), cv::FILLED);
  cv::rectangle(dark, cv::Rect(38, 10, 25, 25), cv::Scalar(255), cv::FILLED);  // 3 px gap
  const DarkComponents components = labelDarkComponents(dark);
  ASSERT_EQ(components.count(), 3);
  const ComponentMask mask = cleanComponentMask(components, 1, 11, 5, kFillAnyHole);
  const auto outlines = extractOutlines(mask);
  ASSERT_EQ(outlines.size(), 1u);
  EXPECT_LE(cv::boundingRect(outlines[0]).width, 26);
}

TEST(CleanComponentMask, FillsTheWhiteCodeCellsOfAMarker) {
  cv::Mat grey(100, 100, CV_8U, cv::Scalar(230));
  drawMarkerAt(grey, 3, 36, {30, 30});
  const DarkComponents components = labelDarkComponents(thresholdDarkAdaptive(grey, 19, 7));
  int marker = 0;
  for (int l = 1; l < components.count(); ++l)
    if (components.box(l).width >= 36) marker = l;
  ASSERT_GT(marker, 0);
  const ComponentMask mask = cleanComponentMask(components, marker, 13, 7, kCodeAreaHoles);
  EXPECT_GT(cv::countNonZero(mask.mask), 0.95 * 36 * 36);
}

TEST(CleanComponentMask, DoesNotFillAMarginEnclosedByARingJoinedToTheBorder) {
  // A solid 30 px square (module 5 px), a thin dark ring 1.5 modules outside it (the floor
  // the threshold reads dark next to a bright margin) and a thin stroke joining the two.
  cv::Mat dark = cv::Mat::zeros(90, 90, CV_8U);
  cv::rectangle(dark, cv::Rect(30, 30, 30, 30), cv::Scalar(255), cv::FILLED);
  cv::rectangle(dark, cv::Rect(22, 22, 46, 46), cv::Scalar(255), 2);
  cv::line(dark, {23, 45}, {30, 45}, cv::Scalar(255), 2);
  const DarkComponents components = labelDarkComponents(dark);
  ASSERT_EQ(components.count(), 2);  // one component: square, stroke and ring
  const double code_area_holes = (4 * 1.4142 + 1.0) * 5;
  const ComponentMask mask = cleanComponentMask(components, 1, 1, 9, code_area_holes);
  const auto outlines = extractOutlines(mask);
  ASSERT_EQ(outlines.size(), 1u);
  const cv::Rect box = cv::boundingRect(outlines[0]);
  EXPECT_NEAR(box.width, 30, 2);  // the square alone: ring and stroke opened away
  EXPECT_NEAR(box.height, 30, 2);
}

// Distance from a point to the nearest of some corners.
double distanceToNearest(const cv::Point2f& p, const std::vector<cv::Point>& corners) {
  double nearest = 1e9;
  for (const cv::Point& c : corners) nearest = std::min(nearest, cv::norm(p - cv::Point2f(c)));
  return nearest;
}

// A 30 px marker mask (module 5 px) with its code area white, the thin dark ring the
// threshold reads on the floor 1.5 modules outside a bright margin, and two strokes from
// that ring to the border: the piece of margin between the strokes is a hole small enough
// to be a code cell.
cv::Mat markerWithStrokesToARing() {
  cv::Mat dark = cv::Mat::zeros(90, 90, CV_8U);
  cv::rectangle(dark, cv::Rect(30, 30, 30, 30), cv::Scalar(255), cv::FILLED);
  cv::rectangle(dark, cv::Rect(35, 35, 20, 20), cv::Scalar(0), cv::FILLED);  // code area
  cv::rectangle(dark, cv::Rect(22, 22, 46, 46), cv::Scalar(255), 1);         // 1 px ring
  cv::line(dark, {37, 22}, {37, 30}, cv::Scalar(255), 2);
  cv::line(dark, {48, 22}, {48, 30}, cv::Scalar(255), 2);
  return dark;
}

TEST(HoleWallThickness, IsTheThinnestDarkWallBetweenAHoleAndTheOutside) {
  const cv::Mat dark = markerWithStrokesToARing();
  const MaskHoles holes = findHoles(dark);
  const std::vector<double> wall = holeWallThickness(dark, holes);
  ASSERT_EQ(wall.size(), holes.contours.size());
  bool code_area = false, margin_piece = false;
  for (size_t h = 0; h < wall.size(); ++h) {
    const cv::Rect box = cv::boundingRect(holes.contours[h]);
    if (box.contains({45, 45}) && box.width < 25) {
      code_area = true;
      EXPECT_GE(wall[h], 5.0);  // the border, and what lies beyond it
    }
    if (box.contains({42, 26})) {
      margin_piece = true;
      EXPECT_NEAR(wall[h], 1.0, 0.1);  // the ring
    }
  }
  EXPECT_TRUE(code_area);
  EXPECT_TRUE(margin_piece);
}

TEST(FillContour, FillsWhatDrawContoursFillsForThatContour) {
  // The holes of a thresholded noise image's largest component: thousands of them, many
  // sharing a one-pixel wall, each filled alone and all filled (fillHoles), against
  // cv::drawContours(mask, contours, i, 255, FILLED) for each.
  cv::RNG rng(5);
  cv::Mat grey(120, 150, CV_8U);
  rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
  const DarkComponents components = labelDarkComponents(thresholdDarkAdaptive(grey, 5, 20.0));
  int largest = 1;
  for (int l = 1; l < components.count(); ++l)
    if (components.area(l) > components.area(largest)) largest = l;
  const cv::Mat mask = isolateComponent(components, largest, 1).mask;
  const MaskHoles holes = findHoles(mask);
  ASSERT_GE(holes.contours.size(), 100u);
  cv::Mat reference = mask.clone();
  for (size_t h = 0; h < holes.contours.size(); ++h) {
    cv::Mat alone = mask.clone(), expected = mask.clone();
    fillContour(alone, holes.contours[h]);
    cv::drawContours(expected, holes.contours, static_cast<int>(h), cv::Scalar(255), cv::FILLED);
    ASSERT_EQ(cv::countNonZero(alone != expected), 0) << "hole " << h;
    cv::drawContours(reference, holes.contours, static_cast<int>(h), cv::Scalar(255), cv::FILLED);
  }
  cv::Mat filled = mask.clone();
  fillHoles(filled, holes, 1e9);
  EXPECT_EQ(cv::countNonZero(filled != reference), 0);
  EXPECT_GT(cv::countNonZero(filled), cv::countNonZero(mask));
  // And what holeWallThickness drew before, every hole in one call: the holes of one
  // component do not nest, so filling them together or one by one gives the same mask.
  cv::Mat together = mask.clone();
  cv::drawContours(together, holes.contours, -1, cv::Scalar(255), cv::FILLED);
  EXPECT_EQ(cv::countNonZero(filled != together), 0);
}

TEST(CleanComponentMask, LeavesAMarginPieceWalledOnlyByTheThinRingUnfilled) {
  const DarkComponents components = labelDarkComponents(markerWithStrokesToARing());
  ASSERT_EQ(components.count(), 2);  // one component: square, strokes and ring
  const double module = 5.0;
  const double code_area_holes = (4 * 1.4142 + 1.0) * module;
  const double min_wall = RobustCandidateParams{}.min_hole_wall_modules * module;
  const ComponentMask mask = cleanComponentMask(components, 1, 1, 9, code_area_holes, min_wall);
  const auto outlines = extractOutlines(mask);
  ASSERT_EQ(outlines.size(), 1u);
  const cv::Rect box = cv::boundingRect(outlines[0]);
  EXPECT_NEAR(box.width, 30, 2);  // the square alone: ring and strokes opened away
  EXPECT_NEAR(box.height, 30, 2);
  EXPECT_GT(cv::countNonZero(mask.mask), 0.9 * 30 * 30);  // the code area is filled
}

TEST(FitQuadToOutline, FindsTheSquareBesideABlobFusedToIt) {
  // A blob fused to one side through a neck: its hull hides the square's corner there.
  cv::Mat mask = cv::Mat::zeros(90, 90, CV_8U);
  const std::vector<cv::Point> square{{10, 10}, {40, 10}, {40, 40}, {10, 40}};
  cv::fillConvexPoly(mask, square, cv::Scalar(255));
  cv::rectangle(mask, cv::Rect(38, 28, 14, 8), cv::Scalar(255), cv::FILLED);  // neck
  cv::circle(mask, {60, 38}, 9, cv::Scalar(255), cv::FILLED);                // blob
  const auto outlines = extractOutlines(ComponentMask{mask, {0, 0}});
  ASSERT_EQ(outlines.size(), 1u);
  const QuadSideWindow window{0.75 * 30 - 2, 1.25 * 30 + 2, 0.7};
  const auto quad = fitQuadToOutline(outlines[0], 0.12 * 30, 5.0, window);
  ASSERT_TRUE(quad.has_value());
  for (const cv::Point2f& corner : *quad) {
    EXPECT_LT(distanceToNearest(corner, square), 1.5);
  }
}

TEST(FitQuadToOutline, FollowsTheSquareNotAStrokeLeavingIt) {
  cv::Mat mask = cv::Mat::zeros(60, 60, CV_8U);
  const std::vector<cv::Point> square{{30, 5}, {50, 25}, {30, 45}, {10, 25}};
  cv::fillConvexPoly(mask, square, cv::Scalar(255));
  cv::line(mask, {40, 15}, {55, 5}, cv::Scalar(255), 4);  // a thick stroke near a corner
  const auto outlines = extractOutlines(ComponentMask{mask, {0, 0}});
  ASSERT_EQ(outlines.size(), 1u);
  const auto quad = fitQuadToOutline(outlines[0], 2.0, 3.0);
  ASSERT_TRUE(quad.has_value());
  for (const cv::Point2f& corner : *quad) {
    EXPECT_LT(distanceToNearest(corner, square), 1.5);
  }
}

TEST(ApproximateQuad, TakesTheCornersFromTheSidesNotFromAStrokeStubAtACorner) {
  // What is left of a thick stroke after the opening, at a corner of a 30 px square: the
  // Douglas-Peucker quad takes the stub's tip for the corner.
  cv::Mat mask = cv::Mat::zeros(70, 70, CV_8U);
  const std::vector<cv::Point> square{{20, 20}, {49, 20}, {49, 49}, {20, 49}};
  cv::fillConvexPoly(mask, square, cv::Scalar(255));
  cv::line(mask, {22, 47}, {17, 55}, cv::Scalar(255), 4);
  const auto outlines = extractOutlines(ComponentMask{mask, {0, 0}});
  ASSERT_EQ(outlines.size(), 1u);
  const double a = 30.0;
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(outlines[0], polygon, 1.5 * 0.12 * a, true);  // approximateQuad's second try
  ASSERT_EQ(polygon.size(), 4u);  // the case: four vertices, one of them on the stub
  ASSERT_GT(distanceToNearest(square[3], polygon), 3.0);  // no vertex on the corner under the stub
  const QuadSideWindow window{0.75 * a - 2, 1.25 * a + 2, 0.7};
  const auto quad = approximateQuad(outlines[0], 0.12 * a, 0.2 * a, a / 6, window);
  ASSERT_TRUE(quad.has_value());
  for (const cv::Point2f& corner : *quad) {
    EXPECT_LT(distanceToNearest(corner, square), 1.0);
  }
}

TEST(RefitQuadSides, FitsEachSideToTheOutlineAndIntersects) {
  cv::Mat mask = cv::Mat::zeros(60, 60, CV_8U);
  const std::vector<cv::Point> square{{30, 5}, {50, 25}, {30, 45}, {10, 25}};
  cv::fillConvexPoly(mask, square, cv::Scalar(255));
  const auto outlines = extractOutlines(ComponentMask{mask, {0, 0}});
  ASSERT_EQ(outlines.size(), 1u);
  // Start from corners 3 px off the true ones.
  const std::vector<cv::Point2f> start{{33, 6}, {50, 28}, {27, 44}, {11, 22}};
  const auto quad = refitQuadSides(outlines[0], start, 5.0);
  ASSERT_TRUE(quad.has_value());
  for (int i = 0; i < 4; ++i) EXPECT_LT(cv::norm((*quad)[i] - cv::Point2f(square[i])), 1.0);
}

TEST(IsMarkerQuad, AcceptsConvexQuadsOfTheExpectedSideOnly) {
  const std::vector<cv::Point2f> square{{0, 0}, {30, 0}, {30, 30}, {0, 30}};
  const std::vector<cv::Point2f> concave{{0, 0}, {30, 0}, {10, 10}, {0, 30}};
  const std::vector<cv::Point2f> thin{{0, 0}, {30, 0}, {30, 8}, {0, 8}};
  const std::vector<cv::Point2f> pentagon{{0, 0}, {30, 0}, {35, 15}, {30, 30}, {0, 30}};
  EXPECT_TRUE(isMarkerQuad(square, 24, 36, 0.7));
  EXPECT_FALSE(isMarkerQuad(square, 32, 40, 0.7));
  EXPECT_FALSE(isMarkerQuad(concave, 5, 40, 0.0));
  EXPECT_FALSE(isMarkerQuad(thin, 5, 40, 0.7));
  EXPECT_FALSE(isMarkerQuad(pentagon, 5, 40, 0.0));
}

TEST(QuadRejection, SaysWhyIsMarkerQuadRefusesAndNothingWhenItAccepts) {
  const std::vector<cv::Point2f> square{{0, 0}, {30, 0}, {30, 30}, {0, 30}};
  const std::vector<cv::Point2f> concave{{0, 0}, {30, 0}, {10, 10}, {0, 30}};
  const std::vector<cv::Point2f> thin{{0, 0}, {30, 0}, {30, 8}, {0, 8}};
  const std::vector<cv::Point2f> pentagon{{0, 0}, {30, 0}, {35, 15}, {30, 30}, {0, 30}};
  EXPECT_EQ(quadRejection(square, {24, 36, 0.7}), "");
  EXPECT_EQ(quadRejection(square, {32, 40, 0.7}), "side 30 px < 32");
  EXPECT_EQ(quadRejection(square, {5, 20, 0.7}), "side 30 px > 20");
  EXPECT_EQ(quadRejection(concave, {5, 40, 0.0}), "not convex");
  EXPECT_EQ(quadRejection(thin, {5, 40, 0.7}), "sides 0.267 < 0.7");
  EXPECT_EQ(quadRejection(pentagon, {5, 40, 0.0}), "5 vertices");
}

TEST(CandidateScales, TileTheSearchedRange) {
  EXPECT_EQ(candidateScales({20, 20}, 0.25), std::vector<double>{20});
  const std::vector<double> scales = candidateScales({12, 120}, 0.25);
  ASSERT_GE(scales.size(), 2u);
  EXPECT_NEAR(scales.front() * 0.75, 12.0, 1e-9);
  EXPECT_GE(scales.back() * 1.25, 120.0);
  for (size_t k = 1; k < scales.size(); ++k)
    EXPECT_NEAR(scales[k] * 0.75, scales[k - 1] * 1.25, 1e-9);  // contiguous windows
}

TEST(DetectCandidates, FindsAMarkerOutlineInClockwiseOrder) {
  cv::Mat grey(120, 160, CV_8U, cv::Scalar(180));
  drawMarkerAt(grey, 7, 30, {60, 40});
  const auto candidates = detectCandidates(grey, paramsForSide(30));
  ASSERT_EQ(candidates.size(), 1u);
  const auto& c = candidates[0].corners;
  const cv::Point2f d1 = c[1] - c[0], d2 = c[2] - c[0];
  EXPECT_GT(d1.x * d2.y - d1.y * d2.x, 0.0f);
  const cv::Rect box = cv::boundingRect(std::vector<cv::Point2f>(c.begin(), c.end()));
  EXPECT_NEAR(box.x, 60, 2);
  EXPECT_NEAR(box.y, 40, 2);
  EXPECT_NEAR(box.width, 30, 3);
}

TEST(DetectCandidates, DropsAMarkerTheImageBorderCuts) {
  // Cut: the black square runs 6 px past the left border, its outline follows the border.
  cv::Mat canvas(120, 172, CV_8U, cv::Scalar(180));
  drawMarkerAt(canvas, 7, 30, {6, 40});
  const cv::Mat cut = canvas(cv::Rect(12, 0, 160, 120)).clone();
  EXPECT_TRUE(detectCandidates(cut, paramsForSide(30)).empty());
  // Inside, with the margin the corner refiner needs: kept.
  cv::Mat inside(120, 160, CV_8U, cv::Scalar(180));
  drawMarkerAt(inside, 7, 30, {8, 40});
  const std::vector<MarkerCandidate> kept = detectCandidates(inside, paramsForSide(30));
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_FALSE(kept[0].near_image_border);
}

TEST(DetectCandidates, FlagsAMarkerNearTheImageBorder) {
  // The whole marker, 1 px of its margin left: a candidate, flagged for the detector to
  // keep only on refined corners (OpenCV's rule, 3 px, would drop it).
  cv::Mat canvas(120, 160, CV_8U, cv::Scalar(180));
  drawMarkerAt(canvas, 7, 30, {1, 40});
  const std::vector<MarkerCandidate> found = detectCandidates(canvas, paramsForSide(30));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(found[0].near_image_border);
}

// How many of the search's quad records give `reason`.
size_t quadsRefusedFor(const CandidateDebug& debug, const std::string& reason) {
  return static_cast<size_t>(std::count_if(debug.quads.begin(), debug.quads.end(),
                                           [&](const QuadRecord& q) { return q.rejected == reason; }));
}

TEST(SearchCandidateComponents, DoesNotFitAQuadToAnOutlineOfManyPerimeters) {
  // Vertical stripes, 38 px wide: the pixels of the robust_raw_image fuzzer's slow input
  // (tests/fuzz/regressions/robust_raw_image/stripes_38x3449_side6px.bin), 200 of its 3 449
  // rows. At a = 6 px, opened components outline 2 600 px, against 16 perimeters of the
  // largest side searched (16 × 4 × 9.5 = 608 px): not fitted. The fit costs the outline's
  // length times its vertices: 1.2 s on the whole image.
  static const unsigned char kPixels[] = {
      0x04, 0xa2, 0x9f, 0xa0, 0x28, 0xa1, 0x9f, 0x00, 0x51, 0x1f, 0x98, 0x98, 0x98, 0x00, 0x93,
      0x92, 0x94, 0x41, 0x92, 0x07, 0x93, 0x8f, 0x92, 0x9b, 0x01, 0x00, 0x00, 0x00, 0x00, 0xff,
      0xff, 0x05, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x09, 0x00, 0x00, 0x00, 0x00, 0x8c,
      0x82, 0x87, 0x82, 0x7f, 0xc6, 0x8b, 0x86, 0x85, 0x88, 0x92, 0x99, 0x99, 0x80, 0x7d, 0x79,
      0x88};
  cv::Mat stripes(200, 38, CV_8U);
  for (int i = 0; i < stripes.rows * stripes.cols; ++i) stripes.data[i] = kPixels[i % sizeof kPixels];
  RobustCandidateParams params = paramsForSide(6);
  CandidateDebug guarded;
  CandidateComponents found = findCandidateComponents(stripes, params, &guarded);
  EXPECT_TRUE(searchCandidateComponents(found, {}, &guarded).empty());
  EXPECT_GE(quadsRefusedFor(guarded, "outline too long"), 1u);
  // Without the bound, the same outlines are fitted (and give no marker-sized quad either).
  params.max_outline_perimeters = 1e9;
  CandidateDebug unbounded;
  CandidateComponents all = findCandidateComponents(stripes, params, &unbounded);
  EXPECT_TRUE(searchCandidateComponents(all, {}, &unbounded).empty());
  EXPECT_EQ(quadsRefusedFor(unbounded, "outline too long"), 0u);
  EXPECT_EQ(unbounded.quads.size(), guarded.quads.size());
}

TEST(InsideImageBorder, NeedsEveryCornerAtTheDistanceFromEachBorder) {
  const cv::Size size(100, 80);
  EXPECT_TRUE(insideImageBorder({{{3, 3}, {96, 3}, {96, 76}, {3, 76}}}, size, 3.0));
  EXPECT_FALSE(insideImageBorder({{{2.9f, 10}, {50, 10}, {50, 50}, {10, 50}}}, size, 3.0));
  EXPECT_FALSE(insideImageBorder({{{10, 10}, {96.1f, 10}, {50, 50}, {10, 50}}}, size, 3.0));
  EXPECT_FALSE(insideImageBorder({{{10, 10}, {50, 10}, {50, 76.1f}, {10, 50}}}, size, 3.0));
}

TEST(DetectCandidates, IgnoresSquaresOfAnotherSize) {
  cv::Mat grey(120, 160, CV_8U, cv::Scalar(180));
  drawMarkerAt(grey, 7, 30, {60, 40});
  EXPECT_TRUE(detectCandidates(grey, paramsForSide(60)).empty());
  EXPECT_TRUE(detectCandidates(grey, paramsForSide(15)).empty());
}

TEST(DetectCandidates, SearchesARangeWhenTheAltitudeIsUnknown) {
  cv::Mat grey(200, 300, CV_8U, cv::Scalar(180));
  drawMarkerAt(grey, 1, 18, {20, 20});
  drawMarkerAt(grey, 2, 90, {150, 60});
  RobustCandidateParams params;
  params.side_px = {12, 120};
  const auto candidates = detectCandidates(grey, params);
  // Candidate outlines are rough (the opening rounds their corners): within 10%.
  bool small = false, large = false;
  for (const auto& c : candidates) {
    const double side = cv::norm(c.corners[1] - c.corners[0]);
    small |= std::abs(side - 18) < 1.8;
    large |= std::abs(side - 90) < 9;
  }
  EXPECT_TRUE(small);
  EXPECT_TRUE(large);
}

TEST(SearchCandidateComponents, DoesNotSearchInsideAMarkerTheCallerRead) {
  // A large marker searched with a range whose middle (the threshold window's scale) is far
  // below its side: a threshold window of a few small modules reads only the edges of its
  // wide black border, so its code cells and the inner edge of the border come apart as
  // smaller squares of their own.
  cv::Mat grey(160, 200, CV_8U, cv::Scalar(180));
  drawMarkerAt(grey, 4, 72, {60, 40});
  RobustCandidateParams params;
  params.side_px = {8, 80};
  // The robust detector's decoding phase, with every clean quad reading as a marker: the
  // clean quads in order, except those inside a marker read.
  CandidateComponents found = findCandidateComponents(grey, params);
  std::vector<std::array<cv::Point2f, 4>> markers;
  for (const CandidateComponent& c : found.selected) {
    if (c.clean && !liesInsideAMarker(c, markers)) markers.push_back(c.clean->corners);
  }
  ASSERT_EQ(markers.size(), 1u);  // the marker's outline, taken as it is
  const cv::Rect box = cv::boundingRect(std::vector<cv::Point2f>(markers[0].begin(), markers[0].end()));
  EXPECT_NEAR(box.width, 72, 3);
  EXPECT_TRUE(searchCandidateComponents(found, markers).empty());
  // A clean quad that does not read leaves its component and the squares inside it to the
  // search (a stroke joined to a border may outline a quad larger than the marker).
  CandidateComponents unread = findCandidateComponents(grey, params);
  CandidateDebug searched;
  EXPECT_GT(searchCandidateComponents(unread, {}, &searched).size(), 1u);
  int outline = -1;  // the outline's component
  for (const CandidateComponent& c : unread.selected)
    if (c.clean && c.clean->corners == markers[0]) outline = c.label;
  ASSERT_GE(outline, 1);
  EXPECT_TRUE(std::any_of(searched.masks.begin(), searched.masks.end(),
                          [&](const MaskRecord& m) { return m.label == outline; }));
  // detectCandidates, without a decoder, takes every clean quad as read: the outline alone.
  EXPECT_EQ(detectCandidates(grey, params).size(), 1u);
}

TEST(FindCandidateComponents, TakesACleanMarkerAsItIsAndLeavesTheRestToTheSearch) {
  cv::Mat grey(120, 160, CV_8U, cv::Scalar(180));
  drawMarkerAt(grey, 7, 30, {60, 40});
  CandidateComponents found = findCandidateComponents(grey, paramsForSide(30));
  ASSERT_FALSE(found.selected.empty());
  const CandidateComponent& largest = found.selected.front();
  EXPECT_TRUE(largest.taken_as_is);
  ASSERT_TRUE(largest.clean);
  EXPECT_EQ(detectCandidates(grey, paramsForSide(30)).front().corners, largest.clean->corners);
  for (size_t k = 1; k < found.selected.size(); ++k) {  // largest box first
    EXPECT_GE(found.components.box(found.selected[k - 1].label).area(),
              found.components.box(found.selected[k].label).area());
  }
}

// A dark 30 px square (module 5 px) on a bright floor whose code area comes within a pixel
// of its left side, with a stroke leaving its right side (so the search runs on it): the
// code area is a hole with a one-pixel wall, thinner than min_hole_wall_modules.
cv::Mat squareWithAThinWalledCodeArea() {
  cv::Mat grey(100, 120, CV_8U, cv::Scalar(200));
  cv::rectangle(grey, cv::Rect(40, 35, 30, 30), cv::Scalar(20), cv::FILLED);
  cv::rectangle(grey, cv::Rect(41, 40, 24, 20), cv::Scalar(200), cv::FILLED);  // 1 px wall on the left
  cv::line(grey, {69, 50}, {95, 80}, cv::Scalar(20), 2);
  return grey;
}

bool hasQuadNear(const std::vector<MarkerCandidate>& candidates, const cv::Rect& square) {
  return std::any_of(candidates.begin(), candidates.end(), [&](const MarkerCandidate& c) {
    const cv::Rect box = cv::boundingRect(std::vector<cv::Point2f>(c.corners.begin(), c.corners.end()));
    return std::abs(box.x - square.x) <= 2 && std::abs(box.y - square.y) <= 2 &&
           std::abs(box.width - square.width) <= 3 && std::abs(box.height - square.height) <= 3;
  });
}

TEST(SearchWithThinWalledHoles, FillsTheHolesThePhaseBeforeLeftOpenAndFindsTheSquare) {
  const cv::Mat grey = squareWithAThinWalledCodeArea();
  const cv::Rect square(40, 35, 30, 30);
  CandidateComponents found = findCandidateComponents(grey, paramsForSide(30));
  // Left open, the hole makes the square a ring the 1.5-module opening removes.
  EXPECT_FALSE(hasQuadNear(searchCandidateComponents(found, {}), square));
  size_t thin = 0;
  for (const CandidateComponent& c : found.selected) thin += c.thin_walled.contours.size();
  EXPECT_EQ(thin, 1u);
  CandidateDebug debug;
  EXPECT_TRUE(hasQuadNear(searchWithThinWalledHoles(found, {}, &debug), square));
  EXPECT_EQ(debug.thin_walled_retried.size(), 1u);
  // Once is enough: the holes are filled now.
  EXPECT_TRUE(searchWithThinWalledHoles(found, {}).empty());
}

TEST(SearchWithThinWalledHoles, LeavesAComponentThatHoldsAMarkerReadAlone) {
  const cv::Mat grey = squareWithAThinWalledCodeArea();
  CandidateComponents found = findCandidateComponents(grey, paramsForSide(30));
  searchCandidateComponents(found, {});
  const std::vector<std::array<cv::Point2f, 4>> read{{cv::Point2f(44, 39), {66, 39}, {66, 61}, {44, 61}}};
  EXPECT_TRUE(searchWithThinWalledHoles(found, read).empty());
}

TEST(CandidateDebug, RecordsEachStageWithoutChangingTheCandidates) {
  cv::Mat grey(200, 300, CV_8U, cv::Scalar(180));
  drawMarkerAt(grey, 1, 18, {20, 20});
  drawMarkerAt(grey, 2, 90, {150, 60});
  cv::line(grey, {150, 100}, {120, 140}, cv::Scalar(30), 3);  // a stroke: the search runs
  RobustCandidateParams params;
  params.side_px = {12, 120};
  CandidateDebug debug;
  CandidateComponents quiet = findCandidateComponents(grey, params);
  CandidateComponents recorded = findCandidateComponents(grey, params, &debug);
  const std::vector<MarkerCandidate> without = searchCandidateComponents(quiet, {});
  const std::vector<MarkerCandidate> with = searchCandidateComponents(recorded, {}, &debug);
  ASSERT_EQ(with.size(), without.size());
  for (size_t k = 0; k < with.size(); ++k) EXPECT_EQ(with[k].corners, without[k].corners);
  EXPECT_EQ(debug.dark.size(), grey.size());
  EXPECT_EQ(debug.components.labels.size(), grey.size());
  EXPECT_EQ(debug.selected.size(), recorded.selected.size());
  EXPECT_EQ(debug.scales_px.size(), recorded.scales.size());
  EXPECT_FALSE(debug.masks.empty());
  size_t candidates = 0;
  for (const QuadRecord& q : debug.quads) candidates += !q.clean && q.rejected.empty() ? 1 : 0;
  EXPECT_EQ(candidates, with.size());
}

TEST(DetectCandidates, ASideLongerThanTheImageFindsNothingWithoutBuildingItsDisk) {
  cv::Mat grey(120, 160, CV_8U, cv::Scalar(180));
  drawMarkerAt(grey, 7, 30, {60, 40});
  EXPECT_TRUE(detectCandidates(grey, paramsForSide(1e9)).empty());  // threw: out of memory
  RobustCandidateParams params;
  params.side_px = {12, 1e9};  // the scales that fit are still searched
  EXPECT_FALSE(detectCandidates(grey, params).empty());
}

}  // namespace
}  // namespace airground::perception
