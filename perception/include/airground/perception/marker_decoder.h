#pragma once
// Decoding of a candidate quad against an ArUco dictionary (any OpenCV predefined one or a
// custom one): the b×b cells are sampled through the quad's homography, thresholded
// (Otsu on the cell means), the black border is checked, and the inner bits are matched
// against the dictionary in its four rotations with error correction.
//
//   corners ─► sampleCellMeans ─► otsuThreshold ─► countBorderErrors ─► identify
//
// A small marker whose cells do not read is read once more on its cell means sharpened
// (sharpenCellMeans), undoing the blur between neighbouring cells.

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
  /// A marker whose module (its mean side over the cells across it) is under this many
  /// pixels, and whose cells do not read as a code, is read once more on its cell means
  /// sharpened (sharpenCellMeans). At that size the camera's blur (σ of 0.5 to 1 px, and
  /// the pixels' own width) mixes each cell's centre with its neighbours: a dark cell
  /// between bright ones reads grey, above the threshold. Above 2.5 px a cell's centre
  /// sample is 1.25 px from its edges, beyond that blur. 0 never sharpens.
  double sharpen_below_module_px = 2.5;
  /// The strength α of that sharpening (sharpenCellMeans). With 0.5, 5 of the 10 markers
  /// the `strokes` 400 set missed (8.6 to 12.6 px, modules of 1.4 to 2.1 px, blur σ up to
  /// 0.85 px) decode on their true corners; each of them also with 0.25 and with 0.75.
  double sharpen_strength = 0.5;
  /// A read on the sharpened means stands on a model of the blur, so it is kept only where
  /// that model, applied to the code read, explains the cell means as sampled (fitCellBlur):
  /// a mixing w ≥ min_sharpened_mixing and a residual RMS at most this fraction of the
  /// fitted contrast. Measured: the 5 markers of the `strokes` 400 set the sharpening
  /// reads, 0.065 to 0.093; the 5 codes it read on opencv-doc's images
  /// without this check (a plot, screenshots, a wooden board), 0.15 to 0.74.
  double max_sharpened_fit_residual = 0.12;
  /// Blur mixes cells, it never unmixes them: w < 0 is no blur (2 of those 5 codes).
  double min_sharpened_mixing = 0.0;
};

/// The blur model behind sharpenCellMeans, fitted by least squares to the cell means of a
/// read code: m(r,c) = offset + contrast·b(r,c) + contrast·w·(n̄(r,c) − b(r,c)), where b is
/// the code's bit (1 white, its border 0) and n̄ the mean of its 4 neighbours' bits, a
/// neighbour outside the grid counting as white (the marker's margin).
struct CellBlurFit {
  double offset = 0.0;
  double contrast = 0.0;
  /// w: the weight of n̄ − b relative to the contrast. In sharpenCellMeans' terms it is 4w,
  /// the strength α that undoes the blur to first order: the 5 markers of the `strokes`
  /// 400 set read sharpened fit 0.52 to 0.57, beside the α = 0.5 they are read with.
  double mixing = 0.0;
  /// RMS of the residuals over the contrast (infinite for a contrast ≤ 0).
  double residual = 0.0;
};
CellBlurFit fitCellBlur(const cv::Mat& means, const cv::Mat& bits);

/// A decoded marker.
struct DecodedMarker {
  int id = -1;
  /// Quarter turns applied to the candidate's corners so corner 0 is the marker's top-left.
  int rotation = 0;
  /// Bits that differ from the dictionary's code (0 for a perfect read).
  int bit_errors = 0;
  /// Corners in OpenCV's marker order: top-left, top-right, bottom-right, bottom-left.
  std::array<cv::Point2f, 4> corners;
  /// Read on the sharpened cell means (MarkerDecoderParams::sharpen_below_module_px).
  bool sharpened = false;
  /// The bits as the code reads (1 white), border included, in the candidate's orientation.
  cv::Mat bits;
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

/// The cell means with the blur between neighbouring cells undone to first order, an
/// unsharp mask on the cell grid: m'(r,c) = m(r,c) + α (m(r,c) − the mean of its 4-neighbours
/// in the grid). If blur mixes a fraction w of each 4-neighbour into a cell's mean,
/// m = (1 − 4w) b + w Σ b_neighbours = b − 4w (b − mean of b's neighbours), and α = 4w
/// undoes it where the neighbours' means stand for their values. Cells on the grid's edge
/// use the neighbours they have (the margin outside is not sampled).
cv::Mat sharpenCellMeans(const cv::Mat& means, double strength);

/// Number of cells in the outer border_bits rings of a bit matrix (1 = white) that are not
/// black.
int countBorderErrors(const cv::Mat& bits, int border_bits);

/// Decodes the quad; empty when the border, the contrast or the code does not match.
std::optional<DecodedMarker> decodeMarker(const cv::Mat& grey,
                                          const std::array<cv::Point2f, 4>& corners,
                                          const cv::aruco::Dictionary& dictionary,
                                          const MarkerDecoderParams& params = {});

}  // namespace airground::perception
