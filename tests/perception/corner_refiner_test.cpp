#include "airground/perception/corner_refiner.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "airground/perception/candidate_detector.h"

namespace airground::perception {
namespace {

constexpr int kSubsamples = 16;

// A dark quad on a bright background: each pixel's value is its covered area, from 16×16
// point samples at the centres of its sub-pixels (OpenCV's convention: pixel (x, y) covers
// [x-½, x+½]×[y-½, y+½]), so the edges are exactly where `corners` say; then blurred.
cv::Mat renderQuad(const std::array<cv::Point2f, 4>& corners, double blur_sigma) {
  const std::vector<cv::Point2f> polygon(corners.begin(), corners.end());
  cv::Mat image(120, 160, CV_8U);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      // Only pixels the edge crosses need sub-samples.
      const double distance = cv::pointPolygonTest(polygon, cv::Point2f(x, y), true);
      if (std::abs(distance) > 1.0) {
        image.at<unsigned char>(y, x) = distance > 0 ? 30 : 200;
        continue;
      }
      int inside = 0;
      for (int i = 0; i < kSubsamples; ++i) {
        for (int j = 0; j < kSubsamples; ++j) {
          const cv::Point2f p(x - 0.5f + (j + 0.5f) / kSubsamples, y - 0.5f + (i + 0.5f) / kSubsamples);
          inside += cv::pointPolygonTest(polygon, p, false) > 0 ? 1 : 0;
        }
      }
      const double covered = static_cast<double>(inside) / (kSubsamples * kSubsamples);
      image.at<unsigned char>(y, x) = cv::saturate_cast<unsigned char>(200.0 - 170.0 * covered);
    }
  }
  if (blur_sigma > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), blur_sigma);
  return image;
}

std::array<cv::Point2f, 4> squareCorners(cv::Point2f centre, double side, double angle) {
  std::array<cv::Point2f, 4> corners;
  const double offsets[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  for (int i = 0; i < 4; ++i) {
    const double x = offsets[i][0] * side, y = offsets[i][1] * side;
    corners[i] = centre + cv::Point2f(static_cast<float>(x * std::cos(angle) - y * std::sin(angle)),
                                      static_cast<float>(x * std::sin(angle) + y * std::cos(angle)));
  }
  return corners;
}

// The candidate pipeline's own outline of the rendered quad: contour pixel centres.
std::array<cv::Point2f, 4> contourCorners(const cv::Mat& image, double side) {
  RobustCandidateParams params;
  params.side_px = {side, side};
  params.threshold_window_modules = 8.0;
  const std::vector<MarkerCandidate> candidates = detectCandidates(image, params);
  EXPECT_EQ(candidates.size(), 1u) << "side " << side;
  return candidates.empty() ? std::array<cv::Point2f, 4>{} : candidates.front().corners;
}

// The same clockwise corners, starting from the one nearest `first`.
// Rough corners, as a candidate gives them: each true corner moved `shift` px toward the
// centre for every `over` px it lies from it.
std::array<cv::Point2f, 4> towardCentre(const std::array<cv::Point2f, 4>& truth, cv::Point2f centre, float shift,
                                        float over) {
  std::array<cv::Point2f, 4> rough;
  for (int i = 0; i < 4; ++i) rough[i] = truth[i] + shift * (centre - truth[i]) / over;
  return rough;
}

std::array<cv::Point2f, 4> startingNear(const std::array<cv::Point2f, 4>& corners, cv::Point2f first) {
  int start = 0;
  for (int k = 1; k < 4; ++k)
    if (cv::norm(corners[k] - first) < cv::norm(corners[start] - first)) start = k;
  std::array<cv::Point2f, 4> ordered;
  for (int i = 0; i < 4; ++i) ordered[i] = corners[(start + i) % 4];
  return ordered;
}

double cornerRms(const std::array<cv::Point2f, 4>& a, const std::array<cv::Point2f, 4>& b) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += std::pow(cv::norm(a[i] - b[i]), 2);
  return std::sqrt(sum / 4);
}

TEST(CornerRefiner, RecoversSubPixelCornersOfRenderedSquares) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> frac(0.0, 1.0);
  double sum_sq = 0;
  int n = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const cv::Point2f centre(static_cast<float>(70 + 20 * frac(rng)), static_cast<float>(50 + 20 * frac(rng)));
    const double side = 18 + 20 * frac(rng);
    const auto truth = squareCorners(centre, side, frac(rng) * CV_PI / 2);
    const cv::Mat image = renderQuad(truth, 0.4 + 0.5 * frac(rng));
    const auto ordered = startingNear(contourCorners(image, side), truth[0]);
    const auto refined = refineMarkerCorners(image, ordered);
    ASSERT_TRUE(refined.has_value()) << "trial " << trial;
    for (int i = 0; i < 4; ++i) {
      sum_sq += std::pow(cv::norm(refined->corners[i] - truth[i]), 2);
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(sum_sq / n), 0.05);
}

TEST(CornerRefiner, RemovesTheHalfPixelBiasOfContourCorners) {
  const auto truth = squareCorners({80.3f, 60.7f}, 30.0, 0.3);
  const cv::Mat image = renderQuad(truth, 0.6);
  const auto ordered = startingNear(contourCorners(image, 30.0), truth[0]);
  const auto refined = refineMarkerCorners(image, ordered);
  ASSERT_TRUE(refined.has_value());
  // Contour pixel centres sit inside the edge (and the opening rounds the corners).
  EXPECT_GT(cornerRms(ordered, truth), 0.4);
  EXPECT_LT(cornerRms(refined->corners, truth), 0.05);
}

TEST(CornerRefiner, IgnoresADarkStrokeTouchingAnEdge) {
  const auto truth = squareCorners({80.0f, 60.0f}, 32.0, 0.1);
  cv::Mat image = renderQuad(truth, 0.0);
  // A 2-px dark stroke leaving the top edge.
  const cv::Point2f mid = 0.5f * (truth[0] + truth[1]);
  cv::line(image, cv::Point(cvRound(mid.x), cvRound(mid.y)),
           cv::Point(cvRound(mid.x + 8), cvRound(mid.y - 15)), cv::Scalar(30), 2);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.6);
  const std::array<cv::Point2f, 4> rough = towardCentre(truth, cv::Point2f(80, 60), 0.6f, 16.0f);
  const auto refined = refineMarkerCorners(image, rough);
  ASSERT_TRUE(refined.has_value());
  EXPECT_LT(cornerRms(refined->corners, truth), 0.1);
}

TEST(CornerRefiner, CleanEdgesGiveFullConfidenceAtEveryCorner) {
  const auto truth = squareCorners({80.3f, 60.7f}, 30.0, 0.3);
  const cv::Mat image = renderQuad(truth, 0.6);
  const auto refined = refineMarkerCorners(image, startingNear(contourCorners(image, 30.0), truth[0]));
  ASSERT_TRUE(refined.has_value());
  for (int i = 0; i < 4; ++i) EXPECT_GE(refined->confidence[i], 0.9f) << "corner " << i;
}

TEST(CornerRefiner, AStrokeEndingOnACornerLowersThatCornersConfidenceOnly) {
  const auto truth = squareCorners({80.0f, 60.0f}, 40.0, 0.1);
  cv::Mat image = renderQuad(truth, 0.0);
  // A dark blob of radius 9 px over corner 1 (a stroke's end) and a stroke leaving it: the
  // edges next to that corner are hidden over a quarter of the side.
  const cv::Point2f c1 = truth[1];
  cv::circle(image, cv::Point(cvRound(c1.x), cvRound(c1.y)), 9, cv::Scalar(30), cv::FILLED);
  cv::line(image, cv::Point(cvRound(c1.x), cvRound(c1.y)), cv::Point(cvRound(c1.x + 14), cvRound(c1.y - 14)),
           cv::Scalar(30), 3);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.6);
  const std::array<cv::Point2f, 4> rough = towardCentre(truth, cv::Point2f(80, 60), 0.6f, 20.0f);
  const auto refined = refineMarkerCorners(image, rough);
  ASSERT_TRUE(refined.has_value());
  EXPECT_LT(refined->confidence[1], 0.8f);
  for (int i : {0, 2, 3}) EXPECT_GE(refined->confidence[i], 0.9f) << "corner " << i;
  // The hidden corner comes from the clean parts of its two edges.
  EXPECT_LT(cv::norm(refined->corners[1] - truth[1]), 0.3);
}

TEST(CornerRefiner, AStrokeAlongMostOfASideLeavesItsCornerOnTheCleanPart) {
  // A straight dark wedge on the bottom edge, from 45% of the way along it to corner 3, 3.5 px
  // thick there: most of that side's edge points lie on the wedge's far side, in a line.
  const auto truth = squareCorners({80.0f, 60.0f}, 24.0, 0.35);
  cv::Mat image = renderQuad(truth, 0.0);
  const cv::Point2f along = truth[3] - truth[2];
  const cv::Point2f outward = cv::Point2f(along.y, -along.x) / static_cast<float>(cv::norm(along));
  const std::vector<cv::Point> wedge{cv::Point(truth[2] + 0.45f * along), cv::Point(truth[3] + 0.1f * along),
                                     cv::Point(truth[3] + 0.1f * along + 3.5f * outward)};
  cv::fillConvexPoly(image, wedge, cv::Scalar(30), cv::LINE_AA);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.6);
  const std::array<cv::Point2f, 4> rough = towardCentre(truth, cv::Point2f(80, 60), 0.6f, 12.0f);
  const auto refined = refineMarkerCorners(image, rough);
  ASSERT_TRUE(refined.has_value());
  EXPECT_LT(cv::norm(refined->corners[3] - truth[3]), 0.3);
  EXPECT_LT(cornerRms(refined->corners, truth), 0.2);
}

TEST(CornerRefiner, MeasuresASideWhoseMarginTheImageBorderCuts) {
  // The left side 1.5 px from the border (the pixel area starts at -0.5: 2 px of margin):
  // the first pass searches 6 px each side of it, beyond the image. The profiles are cut
  // at the border and the edge is measured inside what is left.
  const auto truth = squareCorners({16.5f, 60.0f}, 30.0, 0.0);
  const cv::Mat image = renderQuad(truth, 0.6);
  const std::array<cv::Point2f, 4> rough = towardCentre(truth, cv::Point2f(16.5f, 60.0f), 1.0f, 15.0f);
  const auto refined = refineMarkerCorners(image, rough);
  ASSERT_TRUE(refined.has_value());
  EXPECT_LT(cornerRms(refined->corners, truth), 0.1);
}

TEST(CornerRefiner, RefusesASideAlongTheImageBorder) {
  // The border cuts the square: its outline's left side is the image's first column, where
  // there is no edge to measure.
  const auto whole = squareCorners({10.0f, 60.0f}, 30.0, 0.0);
  const cv::Mat image = renderQuad(whole, 0.6);
  const std::array<cv::Point2f, 4> outline{{{0.0f, 45.0f}, {25.0f, 45.0f}, {25.0f, 75.0f}, {0.0f, 75.0f}}};
  EXPECT_FALSE(refineMarkerCorners(image, outline).has_value());
}

TEST(CornerRefiner, RefusesAQuadWithoutEdges) {
  const cv::Mat flat(120, 160, CV_8U, cv::Scalar(128));
  EXPECT_FALSE(refineMarkerCorners(flat, squareCorners({80, 60}, 30, 0)).has_value());
}

TEST(FitLineRobust, RejectsOutliers) {
  std::vector<cv::Point2d> points;
  for (int i = 0; i < 30; ++i) points.emplace_back(i, 0.5 * i + 2.0);
  points[10].y += 3.0;
  points[11].y += 2.5;
  points[12].y -= 4.0;
  const auto line = fitLineRobust(points, CornerRefinerParams{});
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(line->direction.y / line->direction.x, 0.5, 1e-6);
  EXPECT_NEAR(line->point.y - 0.5 * line->point.x, 2.0, 1e-6);
}

// The edge y = 0 seen on x in [0, 7], then hidden by a straight stroke whose far side leaves
// it outward (y > 0) over x in [8, 20]: more points on the stroke than on the edge.
std::vector<cv::Point2d> edgeUnderAStroke() {
  std::vector<cv::Point2d> points;
  for (int x = 0; x <= 7; ++x) points.emplace_back(x, 0.02 * ((x % 3) - 1));
  for (int x = 8; x <= 20; ++x) points.emplace_back(x, 0.3 + 0.25 * (x - 8));
  return points;
}

TEST(FitEdgeLine, FindsTheCleanRunWhenAStrokeOutnumbersIt) {
  const std::vector<cv::Point2d> points = edgeUnderAStroke();
  const CornerRefinerParams params;
  // The symmetric fit follows the stroke or a compromise...
  const auto robust = fitLineRobust(points, params);
  ASSERT_TRUE(robust.has_value());
  EXPECT_GT(std::abs(robust->direction.y / robust->direction.x), 0.05);
  // ...the one-sided fit keeps the edge.
  std::vector<double> weights;
  const auto line = fitEdgeLine(points, {0.0, 1.0}, {1.0, 0.0}, params, &weights);
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(line->direction.y / line->direction.x, 0.0, 0.01);
  EXPECT_NEAR(line->point.y - line->direction.y / line->direction.x * line->point.x, 0.0, 0.03);
  ASSERT_EQ(weights.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].x <= 7) {
      EXPECT_GT(weights[i], 0.0) << "x " << points[i].x;
    }
    if (points[i].x >= 10) {
      EXPECT_EQ(weights[i], 0.0) << "x " << points[i].x;
    }
  }
}

// A side's edge points as the refiner measured them on the accuracy suite's `strokes` set
// (their offsets along the outward normal, 1.01 px apart, as logged): the edge is straight to 0.05 px
// over 13 points, then a stroke leaving the side near its end lifts the last three to 0.45,
// 1.12 and 1.22 px. The robust line keeps enough weight on them to lean 0.3 px off the edge
// at that end, with one point inside it by more than 0.2 px and none rejected, which did
// not send fitEdgeLine to its one-sided search before session 15; two points it keeps lie
// outside it by more than 0.2 px, and the points scatter about it by 0.14 px, four times
// their own noise: either sends it there now.
TEST(FitEdgeLine, KeepsTheEdgeWhereAStrokeLiftsTheEndOfTheSide) {
  const double offsets[] = {0.000,  -0.000, -0.037, -0.021, -0.010, 0.006, 0.026, -0.007,
                            -0.033, -0.047, -0.019, -0.045, 0.033,  0.445, 1.120, 1.215};
  std::vector<cv::Point2d> points;
  for (int i = 0; i < 16; ++i) points.emplace_back(1.0106 * i, offsets[i]);
  const CornerRefinerParams params;
  auto heightAt = [](const Line2& l, double x) { return l.point.y + (x - l.point.x) * l.direction.y / l.direction.x; };
  const double end = points.back().x;
  const auto robust = fitLineRobust(points, params);
  ASSERT_TRUE(robust.has_value());
  EXPECT_GT(heightAt(*robust, end), 0.2);
  const auto line = fitEdgeLine(points, {0.0, 1.0}, {1.0, 0.0}, params);
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(heightAt(*line, 0.0), -0.01, 0.05);
  EXPECT_NEAR(heightAt(*line, end), -0.01, 0.05);
}

// The edge y = 0 (noise ±0.03 px) over 8 points, then a curved stroke leaving the far end
// of the side lifts the next 8 smoothly, to 0.7 px. The robust line leans 0.4 px off the
// edge at that end, yet no point lies inside it by more than 0.2 px, none is rejected and
// one only lies outside it by more than 0.2 px: only the points' scatter about it (0.12 px,
// 3.3 times their own noise, from their second differences) sends fitEdgeLine to its
// one-sided search, which counts points on a line within that noise, not the band.
TEST(FitEdgeLine, KeepsTheEdgeWhereACurvedStrokeBendsTheRobustLine) {
  const double noise[] = {0.02, -0.03, 0.01, 0.03, -0.02, 0.0, -0.01, 0.02,
                          -0.02, 0.01, 0.0, -0.01, 0.02, -0.02, 0.01, 0.0};
  std::vector<cv::Point2d> points;
  for (int i = 0; i < 16; ++i) points.emplace_back(i, noise[i] + (i > 7 ? 0.7 * (i - 7) * (i - 7) / 64.0 : 0.0));
  const CornerRefinerParams params;
  auto heightAt = [](const Line2& l, double x) { return l.point.y + (x - l.point.x) * l.direction.y / l.direction.x; };
  const auto robust = fitLineRobust(points, params);
  ASSERT_TRUE(robust.has_value());
  EXPECT_GT(heightAt(*robust, 15.0), 0.3);
  const auto line = fitEdgeLine(points, {0.0, 1.0}, {1.0, 0.0}, params);
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(heightAt(*line, 0.0), 0.0, 0.05);
  EXPECT_LT(std::abs(heightAt(*line, 15.0)), 0.2);
}

TEST(FitEdgeLine, KeepsTheRobustFitOfACleanSide) {
  std::vector<cv::Point2d> points;
  for (int i = 0; i < 20; ++i) points.emplace_back(i, 0.3 * i + 1.0 + 0.03 * ((i * 7) % 5 - 2));
  const CornerRefinerParams params;
  const auto robust = fitLineRobust(points, params);
  const cv::Point2d direction = cv::Point2d(1.0, 0.3) / std::hypot(1.0, 0.3);
  const auto line = fitEdgeLine(points, {-direction.y, direction.x}, direction, params);
  ASSERT_TRUE(robust && line);
  EXPECT_EQ(line->point, robust->point);
  EXPECT_EQ(line->direction, robust->direction);
}

TEST(Intersect, MeetsAtTheCommonPointAndRefusesParallelLines) {
  const Line2 horizontal{{0, 3}, {1, 0}};
  const Line2 vertical{{5, 0}, {0, 1}};
  const auto p = intersect(horizontal, vertical);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 5.0, 1e-12);
  EXPECT_NEAR(p->y, 3.0, 1e-12);
  EXPECT_FALSE(intersect(horizontal, Line2{{0, 7}, {-1, 0}}).has_value());
}

}  // namespace
}  // namespace airground::perception
