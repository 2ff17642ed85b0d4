#pragma once
// Decoding of a candidate quad against an ArUco dictionary (any OpenCV predefined one or a
// custom one): the b×b cells are sampled through the quad's homography, thresholded
// (Otsu on the cell means), the black border is checked, and the inner bits are matched
// against the dictionary in its four rotations with error correction.
//
//   corners ─► sampleCellMeans ─► otsuThreshold ─► countBorderErrors ─► identify

#include <array>
#include <optional>
#include <vector>

#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>

namespace airground::perception {

/// Every knob of the decoder, with its default.
struct MarkerDecoderParams {
  /// Width of the black border, in bits (drawMarker's borderBits; 1 for standard ArUco).
  int border_bits = 1;
  /// Side of the sampled square at the centre of each cell, as a fraction of the cell:
  /// away from the cell edges, where blur and corner error mix neighbouring cells.
  double cell_sample_fraction = 0.5;
  /// Samples per cell along each axis within that square (n² bilinear samples per cell).
  int samples_per_cell_axis = 3;
  /// The samples also stay this many pixels inside the cell's edges, whatever the fraction
  /// above says: on a small marker blur spreads each cell over about a pixel of its
  /// neighbours, and samples near its edges read them. A cell under twice this (a marker of
  /// 6 bits under 12 px) is read at its centre only. 0 keeps the fraction at every size.
  /// With 0.5 alone, 2 of the 91 stroked markers of the accuracy suite's `strokes` set
  /// (10.6 and 10.8 px, modules of 1.8 px) did not decode on their candidates' corners.
  double cell_edge_margin_px = 1.0;
  /// Fraction of border cells allowed to read white (OpenCV's default is 0.35; lower is
  /// stricter against false positives on textured ground).
  double max_border_error_rate = 0.2;
  /// Fraction of the dictionary's maxCorrectionBits corrected (1: its full capacity).
  /// OpenCV's default, 0.6: at full capacity a small (module < 2 px) marker whose margin
  /// strokes blur into the code reads as a neighbouring id; 0.6 corrects nothing in
  /// 4X4_50 (capacity 1) and rounds larger capacities down to 60%.
  double error_correction_rate = 0.6;
  /// Smallest difference between the mean of bright and dark cells, in grey levels: a
  /// candidate without that contrast holds no code. 10 is as low as OpenCV's decoder goes
  /// (minOtsuStdDev 5: a two-level marker's standard deviation is at most half its
  /// contrast), so that the robust detector reads what OpenCV reads in a dim or hazy scene.
  double min_cell_contrast = 10.0;
  /// Under this contrast the cells must also split cleanly in two: Otsu's separability
  /// (Otsu 1979, eq. 12: between-class over total variance of the cell means) at least
  /// min_low_contrast_separability. At low contrast a patch of texture or a drawing can
  /// read as a code of an easy id; a marker's cells stay two tight groups.
  double full_cell_contrast = 20.0;
  /// Measured: every low-contrast read of the markers of the `paper` set with its contrast
  /// cut to a tenth has 0.9 or more; the two false reads it stopped on opencv-doc's images
  /// (ARUCO_ORIGINAL id 0), 0.83 and 0.84. At full contrast strokes take it down to 0.7.
  double min_low_contrast_separability = 0.9;
};

/// A decoded marker.
struct DecodedMarker {
  int id = -1;
  /// Quarter turns applied to the candidate's corners so corner 0 is the marker's top-left.
  int rotation = 0;
  /// Bits that differ from the dictionary's code (0 for a perfect read).
  int bit_errors = 0;
  /// Corners in OpenCV's marker order: top-left, top-right, bottom-right, bottom-left.
  std::array<cv::Point2f, 4> corners;
};

/// Mean grey level of each of the cells×cells cells of the quad (corners clockwise in the
/// image, corner 0 at cell (0,0)), sampled through the homography that maps the unit
/// square onto the quad, over the central cellSampleFraction of each cell. CV_64F, cells×cells, row-major; empty when a sample falls outside
/// the image.
cv::Mat sampleCellMeans(const cv::Mat& grey, const std::array<cv::Point2f, 4>& corners,
                        int cells, const MarkerDecoderParams& params);

/// The fraction of a cell sampled on a quad with this mean side: cell_sample_fraction, less
/// where that would bring the samples within cell_edge_margin_px of the cell's edges.
double cellSampleFraction(double mean_side_px, int cells, const MarkerDecoderParams& params);

/// Otsu's threshold (Otsu 1979) of a set of values: the split that maximises the
/// between-class variance. Returns the mean of the two values around the split.
double otsuThreshold(const cv::Mat& values);

/// Otsu's separability η = σ_B² / σ_T² (Otsu 1979, eq. 12) of a set of values split at
/// `threshold` into the values above it and the others: 1 for two levels, 0.75 for values
/// spread evenly, 0 when all are equal.
double otsuSeparability(const cv::Mat& values, double threshold);

/// Number of cells in the outer border_bits rings of a bit matrix (1 = white) that are not
/// black.
int countBorderErrors(const cv::Mat& bits, int border_bits);

/// Decodes the quad; empty when the border, the contrast or the code does not match.
std::optional<DecodedMarker> decodeMarker(const cv::Mat& grey,
                                          const std::array<cv::Point2f, 4>& corners,
                                          const cv::aruco::Dictionary& dictionary,
                                          const MarkerDecoderParams& params = {});

}  // namespace airground::perception
