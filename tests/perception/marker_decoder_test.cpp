#include "airground/perception/marker_decoder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

namespace airground::perception {
namespace {

constexpr int kCanvas = 140;
constexpr int kOrigin = 30;
constexpr int kSide = 72;

// An upright marker on a white canvas; returns its outline corners (TL, TR, BR, BL), on
// the pixel edges: the marker covers pixels kOrigin .. kOrigin + kSide - 1.
std::array<cv::Point2f, 4> drawUpright(cv::Mat& canvas, const cv::aruco::Dictionary& dict, int id) {
  canvas = cv::Mat(kCanvas, kCanvas, CV_8U, cv::Scalar(220));
  cv::Mat marker;
  dict.drawMarker(id, kSide, marker, 1);
  cv::Mat marker_grey = marker * (200.0 / 255.0) + 20;  // not pure black and white
  marker_grey.copyTo(canvas(cv::Rect(kOrigin, kOrigin, kSide, kSide)));
  const float lo = kOrigin - 0.5f, hi = kOrigin + kSide - 0.5f;
  return {cv::Point2f(lo, lo), cv::Point2f(hi, lo), cv::Point2f(hi, hi), cv::Point2f(lo, hi)};
}

// Paints the inner cell (row, col) of the marker drawn by drawUpright with `value`.
void paintCell(cv::Mat& canvas, int cells, int row, int col, int value) {
  const int cell = kSide / cells;
  canvas(cv::Rect(kOrigin + (col + 1) * cell, kOrigin + (row + 1) * cell, cell, cell)).setTo(value);
}

TEST(OtsuThreshold, SplitsTwoClusters) {
  const cv::Mat values = (cv::Mat_<double>(1, 6) << 20, 25, 30, 200, 210, 190);
  const double t = otsuThreshold(values);
  EXPECT_GT(t, 30);
  EXPECT_LT(t, 190);
}

TEST(OtsuSeparability, IsOneForTwoLevelsAndLowerAsTheValuesSpread) {
  const cv::Mat two = (cv::Mat_<double>(1, 6) << 20, 20, 20, 200, 200, 200);
  EXPECT_DOUBLE_EQ(otsuSeparability(two, otsuThreshold(two)), 1.0);
  // Evenly spread values split in the middle: σ_B² / σ_T² → 3/4 (Otsu 1979).
  cv::Mat even(1, 1000, CV_64F);
  for (int i = 0; i < even.cols; ++i) even.at<double>(0, i) = i;
  EXPECT_NEAR(otsuSeparability(even, otsuThreshold(even)), 0.75, 0.01);
  const cv::Mat flat = (cv::Mat_<double>(1, 4) << 50, 50, 50, 50);
  EXPECT_EQ(otsuSeparability(flat, 50.0), 0.0);
  EXPECT_EQ(otsuSeparability(two, 250.0), 0.0);  // nothing above the threshold
}

TEST(CountBorderErrors, CountsWhiteCellsInTheBorderRing) {
  cv::Mat bits = cv::Mat::ones(6, 6, CV_8U);
  bits.row(0).setTo(0);
  bits.row(5).setTo(0);
  bits.col(0).setTo(0);
  EXPECT_EQ(countBorderErrors(bits, 1), 4);  // column 5 minus its two corners
}

TEST(SampleCellMeans, ReadsEachCellOfTheQuad) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat canvas;
  const auto corners = drawUpright(canvas, *dict, 0);
  const cv::Mat means = sampleCellMeans(canvas, corners, 6, MarkerDecoderParams{});
  ASSERT_EQ(means.rows, 6);
  const cv::Mat bits = cv::aruco::Dictionary::getBitsFromByteList(dict->bytesList.row(0), 4);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(means.at<double>(r + 1, c + 1), bits.at<unsigned char>(r, c) ? 220 : 20, 1.0);
  EXPECT_NEAR(means.at<double>(0, 0), 20, 1.0);
}

TEST(DecodeMarker, ReadsEveryIdAtEveryRotationWithCornerZeroAtTopLeft) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  for (int id = 0; id < dict->bytesList.rows; ++id) {
    cv::Mat canvas;
    std::array<cv::Point2f, 4> truth = drawUpright(canvas, *dict, id);
    for (int quarter = 0; quarter < 4; ++quarter) {
      // The candidate lists the outline clockwise from an arbitrary corner.
      std::array<cv::Point2f, 4> candidate;
      for (int i = 0; i < 4; ++i) candidate[i] = truth[(i + id + quarter) % 4];
      const auto marker = decodeMarker(canvas, candidate, *dict);
      ASSERT_TRUE(marker.has_value()) << "id " << id << " quarter " << quarter;
      EXPECT_EQ(marker->id, id);
      EXPECT_EQ(marker->bit_errors, 0);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(marker->corners[i], truth[i]) << "id " << id;
      // Turn the image a quarter clockwise, and the truth with it.
      cv::rotate(canvas, canvas, cv::ROTATE_90_CLOCKWISE);
      std::array<cv::Point2f, 4> turned;
      for (int i = 0; i < 4; ++i) turned[i] = {kCanvas - 1 - truth[i].y, truth[i].x};
      truth = turned;
    }
  }
}

TEST(DecodeMarker, CorrectsBitErrorsUpToTheDictionaryCapacity) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  ASSERT_GE(dict->maxCorrectionBits, 2);
  cv::Mat canvas;
  const int side_cells = 8;
  const auto corners = drawUpright(canvas, *dict, 42);
  const cv::Mat bits = cv::aruco::Dictionary::getBitsFromByteList(dict->bytesList.row(42), 6);
  for (int k = 0; k < dict->maxCorrectionBits; ++k) {
    const int r = k % 6, c = (2 * k + 1) % 6;
    paintCell(canvas, side_cells, r, c, bits.at<unsigned char>(r, c) ? 20 : 220);
  }
  MarkerDecoderParams full_capacity;
  full_capacity.error_correction_rate = 1.0;
  const auto marker = decodeMarker(canvas, corners, *dict, full_capacity);
  ASSERT_TRUE(marker.has_value());
  EXPECT_EQ(marker->id, 42);
  EXPECT_EQ(marker->bit_errors, dict->maxCorrectionBits);
}

TEST(DecodeMarker, RejectsAQuadWhoseBorderIsNotBlack) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat canvas;
  const auto corners = drawUpright(canvas, *dict, 5);
  canvas(cv::Rect(kOrigin, kOrigin, kSide, kSide / 6)).setTo(220);  // top border row white
  canvas(cv::Rect(kOrigin, kOrigin, kSide / 6, kSide)).setTo(220);  // left column white
  EXPECT_FALSE(decodeMarker(canvas, corners, *dict).has_value());
}

TEST(DecodeMarker, RejectsAPlainDarkSquare) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat canvas(kCanvas, kCanvas, CV_8U, cv::Scalar(220));
  canvas(cv::Rect(kOrigin, kOrigin, kSide, kSide)).setTo(30);
  const float lo = kOrigin - 0.5f, hi = kOrigin + kSide - 0.5f;
  EXPECT_FALSE(decodeMarker(canvas, {{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}}}, *dict).has_value());
}

// A marker `contrast` grey levels from black to white about mid-grey, on a canvas of its
// white: the dim or hazy scene.
std::array<cv::Point2f, 4> drawUprightAtContrast(cv::Mat& canvas, const cv::aruco::Dictionary& dict, int id,
                                                 double contrast) {
  const auto corners = drawUpright(canvas, dict, id);  // 20 (black) and 220 (white)
  canvas.convertTo(canvas, CV_8U, contrast / 200.0, 128.0 - 120.0 * contrast / 200.0);
  return corners;
}

TEST(DecodeMarker, ReadsAMarkerDownToTenGreyLevelsOfContrastAsOpenCvDoes) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  for (const double contrast : {12.0, 16.0, 30.0}) {
    cv::Mat canvas;
    const auto corners = drawUprightAtContrast(canvas, *dict, 7, contrast);
    const auto marker = decodeMarker(canvas, corners, *dict);
    ASSERT_TRUE(marker.has_value()) << "contrast " << contrast;
    EXPECT_EQ(marker->id, 7);
  }
  cv::Mat canvas;
  const auto corners = drawUprightAtContrast(canvas, *dict, 7, 8.0);
  EXPECT_FALSE(decodeMarker(canvas, corners, *dict).has_value()) << "8 grey levels";
}

TEST(DecodeMarker, UnderFullContrastRejectsCellsThatDoNotSplitCleanlyInTwo) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const cv::Mat bits = cv::aruco::Dictionary::getBitsFromByteList(dict->bytesList.row(7), 4);
  // The code of id 7 with each cell's grey spread over a range (a texture that happens to
  // read as a code): the same bright and dark means, but no longer two tight groups.
  auto spread = [&](double contrast, double jitter) {
    cv::Mat canvas;
    drawUprightAtContrast(canvas, *dict, 7, contrast);
    const double black = 128.0 - 0.6 * contrast, white = black + contrast;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        const double offset = jitter * (((r * 4 + c) * 7) % 5 - 2) / 2.0;  // -jitter .. +jitter
        paintCell(canvas, 6, r, c, static_cast<int>(std::lround((bits.at<unsigned char>(r, c) ? white : black) + offset)));
      }
    return canvas;
  };
  const float lo = kOrigin - 0.5f, hi = kOrigin + kSide - 0.5f;
  const std::array<cv::Point2f, 4> corners{{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}}};
  MarkerDecoderParams params;
  const cv::Mat tight = spread(16.0, 0.0), loose = spread(16.0, 6.0);
  const cv::Mat tight_means = sampleCellMeans(tight, corners, 6, params);
  const cv::Mat loose_means = sampleCellMeans(loose, corners, 6, params);
  ASSERT_GE(otsuSeparability(tight_means, otsuThreshold(tight_means)), params.min_low_contrast_separability);
  ASSERT_LT(otsuSeparability(loose_means, otsuThreshold(loose_means)), params.min_low_contrast_separability);
  EXPECT_TRUE(decodeMarker(tight, corners, *dict, params).has_value());
  EXPECT_FALSE(decodeMarker(loose, corners, *dict, params).has_value());
  // The same spread at full contrast is a marker with uneven cells, read as before.
  EXPECT_TRUE(decodeMarker(spread(60.0, 6.0 * 60.0 / 16.0), corners, *dict, params).has_value());
}

TEST(DecodeMarker, RejectsAQuadReachingOutOfTheImage) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat canvas;
  drawUpright(canvas, *dict, 5);
  EXPECT_FALSE(decodeMarker(canvas, {{{-20, -20}, {40, -20}, {40, 40}, {-20, 40}}}, *dict).has_value());
}

TEST(DecodeMarker, DecodesOtherPredefinedAndCustomDictionaries) {
  const auto original = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_ARUCO_ORIGINAL);
  const auto custom = cv::aruco::generateCustomDictionary(12, 5, 3);
  const auto apriltag = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  for (const auto& dict : {original, custom, apriltag}) {
    cv::Mat canvas;
    const int id = dict->bytesList.rows - 1;
    const auto corners = drawUpright(canvas, *dict, id);
    const auto marker = decodeMarker(canvas, corners, *dict);
    ASSERT_TRUE(marker.has_value()) << "markerSize " << dict->markerSize;
    EXPECT_EQ(marker->id, id);
  }
}

TEST(CellSampleFraction, KeepsTheSamplesAPixelInsideEachCell) {
  const MarkerDecoderParams params;  // fraction 0.5, margin 1 px
  EXPECT_DOUBLE_EQ(cellSampleFraction(72.0, 6, params), 0.5);        // 12 px cells: the fraction
  EXPECT_NEAR(cellSampleFraction(18.0, 6, params), 1.0 / 3.0, 1e-12);  // 3 px: 1 px each side
  EXPECT_DOUBLE_EQ(cellSampleFraction(11.0, 6, params), 0.0);        // 1.8 px: the centre only
  MarkerDecoderParams no_margin;
  no_margin.cell_edge_margin_px = 0.0;
  EXPECT_DOUBLE_EQ(cellSampleFraction(11.0, 6, no_margin), 0.5);
}

constexpr int kSmallSide = 11, kSmallAt = 7;

// A marker of 11 px (cells of 1.83 px, not on the pixel grid) blurred as a camera does:
// drawn 8 times larger, area-averaged down (the pixels' integration), then blurred by σ.
cv::Mat renderSmallMarker(const cv::aruco::Dictionary& dict, int id, double sigma) {
  constexpr int kScale = 8;
  cv::Mat fine(25 * kScale, 25 * kScale, CV_8U, cv::Scalar(220)), marker;
  dict.drawMarker(id, kSmallSide * kScale, marker, 1);
  marker = marker * (200.0 / 255.0) + 20;
  marker.copyTo(fine(cv::Rect(kSmallAt * kScale, kSmallAt * kScale, marker.cols, marker.rows)));
  cv::Mat small;
  cv::resize(fine, small, cv::Size(), 1.0 / kScale, 1.0 / kScale, cv::INTER_AREA);
  cv::GaussianBlur(small, small, cv::Size(0, 0), sigma);
  return small;
}

std::array<cv::Point2f, 4> smallMarkerCorners() {
  const float lo = kSmallAt - 0.5f, hi = kSmallAt + kSmallSide - 0.5f;
  return {{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}}};
}

// With the samples a pixel inside the cells, every id reads at σ = 0.6 px (50 of 50, against
// 43 with the samples over half of each cell, as for a large marker, which reach the
// neighbouring cells' blur); at σ = 0.7 px, 48 against 32. Never a wrong id. Sharpening is
// off here: this is the sampling alone.
TEST(DecodeMarker, ReadsASmallBlurredMarkerFromTheCentresOfItsCells) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  MarkerDecoderParams defaults;
  defaults.sharpen_below_module_px = 0.0;
  MarkerDecoderParams spread = defaults;
  spread.cell_edge_margin_px = 0.0;
  for (const double sigma : {0.6, 0.7}) {
    int read = 0, read_spread = 0;
    for (int id = 0; id < dict->bytesList.rows; ++id) {
      const cv::Mat small = renderSmallMarker(*dict, id, sigma);
      for (const MarkerDecoderParams* params : std::array<const MarkerDecoderParams*, 2>{&defaults, &spread}) {
        const auto m = decodeMarker(small, smallMarkerCorners(), *dict, *params);
        EXPECT_FALSE(m && m->id != id) << "id " << id << " sigma " << sigma;
        (params == &spread ? read_spread : read) += m && m->id == id;
      }
    }
    if (sigma == 0.6) {
      EXPECT_EQ(read, dict->bytesList.rows);
    }
    EXPECT_GT(read, read_spread) << "sigma " << sigma;
  }
}

// Blur beyond that turns a dark cell between bright ones grey, above the threshold: the
// sharpened cell means read it again.
TEST(DecodeMarker, ReadsASmallMarkerTheBlurMixesOnItsSharpenedCells) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const MarkerDecoderParams defaults;
  MarkerDecoderParams plain;
  plain.sharpen_below_module_px = 0.0;
  for (const double sigma : {0.7, 0.8, 0.9}) {
    int read = 0, read_plain = 0, sharpened = 0;
    for (int id = 0; id < dict->bytesList.rows; ++id) {
      const cv::Mat small = renderSmallMarker(*dict, id, sigma);
      const auto m = decodeMarker(small, smallMarkerCorners(), *dict, defaults);
      const auto p = decodeMarker(small, smallMarkerCorners(), *dict, plain);
      EXPECT_FALSE(m && m->id != id) << "id " << id << " sigma " << sigma;
      read += m && m->id == id;
      read_plain += p && p->id == id;
      sharpened += m && m->sharpened;
      if (p) {  // what reads plain reads the same way with sharpening on
        ASSERT_TRUE(m.has_value());
        EXPECT_FALSE(m->sharpened);
      }
    }
    std::printf("sigma %.1f: %d of %d read, %d without sharpening\n", sigma, read, dict->bytesList.rows, read_plain);
    EXPECT_EQ(read - read_plain, sharpened);
    EXPECT_GT(read, read_plain) << "sigma " << sigma;
  }
}

TEST(FitCellBlur, RecoversTheBlurThatMadeTheCellMeans) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  // The bits of id 5 in a black border; means made by the model with w = 0.3.
  cv::Mat bits = cv::Mat::zeros(6, 6, CV_8U);
  cv::aruco::Dictionary::getBitsFromByteList(dict->bytesList.rowRange(5, 6), 4).copyTo(bits(cv::Rect(1, 1, 4, 4)));
  auto bit = [&](int r, int c) { return r < 0 || c < 0 || r > 5 || c > 5 ? 1.0 : double(bits.at<unsigned char>(r, c)); };
  cv::Mat means(6, 6, CV_64F);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      const double n = 0.25 * (bit(r - 1, c) + bit(r + 1, c) + bit(r, c - 1) + bit(r, c + 1));
      means.at<double>(r, c) = 30.0 + 150.0 * bit(r, c) + 150.0 * 0.3 * (n - bit(r, c));
    }
  const CellBlurFit fit = fitCellBlur(means, bits);
  EXPECT_NEAR(fit.offset, 30.0, 1e-9);
  EXPECT_NEAR(fit.contrast, 150.0, 1e-9);
  EXPECT_NEAR(fit.mixing, 0.3, 1e-9);
  EXPECT_NEAR(fit.residual, 0.0, 1e-9);
  // The same means read against other bits (id 6's) leave a residual: the model does not
  // explain them.
  cv::Mat other = cv::Mat::zeros(6, 6, CV_8U);
  cv::aruco::Dictionary::getBitsFromByteList(dict->bytesList.rowRange(6, 7), 4).copyTo(other(cv::Rect(1, 1, 4, 4)));
  EXPECT_GT(fitCellBlur(means, other).residual, MarkerDecoderParams().max_sharpened_fit_residual);
}

TEST(DecodeMarker, GivesTheCodesBitsInTheCandidatesOrientation) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat canvas;
  const auto corners = drawUpright(canvas, *dict, 11);
  const cv::Mat drawn = cv::aruco::Dictionary::getBitsFromByteList(dict->bytesList.rowRange(11, 12), 4);
  for (int turn = 0; turn < 4; ++turn) {  // the candidate's corner 0 at each of the marker's
    std::array<cv::Point2f, 4> turned;
    for (int i = 0; i < 4; ++i) turned[i] = corners[(i + turn) % 4];
    const auto marker = decodeMarker(canvas, turned, *dict);
    ASSERT_TRUE(marker.has_value());
    EXPECT_EQ(marker->id, 11);
    const cv::Mat plain = sampleCellMeans(canvas, turned, 6, MarkerDecoderParams()) > 120.0;  // 20 and 220 drawn
    EXPECT_EQ(cv::countNonZero(plain / 255 != marker->bits), 0) << "turn " << turn;
    EXPECT_EQ(cv::countNonZero(marker->bits(cv::Rect(1, 1, 4, 4))), cv::countNonZero(drawn));
  }
}

TEST(SharpenCellMeans, UndoesABlurThatMixesEachCellWithItsNeighbours) {
  // b: a checkerboard of 0 and 100; blur mixes w = 0.1 of each 4-neighbour into each cell.
  cv::Mat b(6, 6, CV_64F), m(6, 6, CV_64F);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) b.at<double>(r, c) = (r + c) % 2 ? 100.0 : 0.0;
  constexpr double w = 0.1;
  for (int r = 1; r < 5; ++r)
    for (int c = 1; c < 5; ++c)
      m.at<double>(r, c) = (1 - 4 * w) * b.at<double>(r, c) +
                           w * (b.at<double>(r - 1, c) + b.at<double>(r + 1, c) + b.at<double>(r, c - 1) + b.at<double>(r, c + 1));
  for (int k = 0; k < 6; ++k)  // the grid's edge as drawn
    m.at<double>(0, k) = b.at<double>(0, k), m.at<double>(5, k) = b.at<double>(5, k),
    m.at<double>(k, 0) = b.at<double>(k, 0), m.at<double>(k, 5) = b.at<double>(k, 5);
  // Inside, m is 40 or 60 (a contrast of 20); with α = 4w, 40 + 0.4 (40 - 60) = 32 and
  // 60 + 0.4 (60 - 40) = 68: a contrast of 36.
  const cv::Mat sharp = sharpenCellMeans(m, 4 * w);
  EXPECT_NEAR(sharp.at<double>(2, 2), 40.0 + 0.4 * (40.0 - 60.0), 1e-9);
  EXPECT_NEAR(sharp.at<double>(2, 3), 60.0 + 0.4 * (60.0 - 40.0), 1e-9);
  EXPECT_GT(sharp.at<double>(2, 3) - sharp.at<double>(2, 2), m.at<double>(2, 3) - m.at<double>(2, 2));
  // A corner cell has two neighbours: (0,0) = 0 beside (0,1) = (1,0) = 100.
  EXPECT_NEAR(sharp.at<double>(0, 0), 0.0 + 0.4 * (0.0 - 100.0), 1e-9);
  // Strength 0 leaves the means as they are.
  EXPECT_EQ(cv::norm(sharpenCellMeans(m, 0.0), m, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace airground::perception
