#pragma once
// Sub-pixel marker corners from lines fitted to the marker's outer edges.
//
// A candidate's corners come from contour pixel centres, about half a pixel inside the
// true edge, and the opening of the candidate pipeline rounds them further. Here each side
// is re-measured on the grey image: along the side's outward normal, the edge point is the
// centroid of the dark-to-bright gradient around its maximum; a robust line (Tukey-weighted total
// least squares) is fitted to each side's points, which rejects the points where a dark
// stroke touches the border; adjacent lines are intersected. For an edge blurred by a
// symmetric point-spread function the gradient's centroid is the edge itself, so the
// corners are unbiased.

#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace airground::perception {

/// Every knob of the corner refiner, with its default.
struct CornerRefinerParams {
  /// Half-length of the search along each side's normal, as a fraction of the side
  /// length (0.2 ≈ 1.2 modules for b = 6): reaches the edge from a candidate outline that
  /// the threshold and the opening shrank by a pixel or two, and stops before the code's
  /// first dark-to-bright transition, two modules inside.
  double search_half_width_fraction = 0.2;
  /// Lower bound of that half-length, in pixels, for small markers.
  double min_search_half_width_px = 1.5;
  /// Spacing of the intensity samples along the normal, in pixels.
  double profile_step_px = 0.5;
  /// Half-width of the gradient centroid around its maximum, in pixels: covers a step
  /// blurred by σ ≤ 1 px plus the pixel's own width.
  double centroid_half_width_px = 2.0;
  /// Part of each side left out at both ends, as a fraction of its length: near the
  /// corners the two edges' blurs mix.
  double end_margin_fraction = 0.12;
  /// Spacing of the edge points along a side, in pixels…
  double point_spacing_px = 1.0;
  /// …but no more than this many points per side: beyond a few dozen, more points cost
  /// time (on large markers) and no longer improve the line.
  int max_points_per_side = 24;
  /// Smallest accepted gradient maximum, in grey levels per pixel.
  double min_gradient = 4.0;
  /// Fewest edge points (after outlier rejection) a side needs.
  int min_points_per_side = 5;
  /// Tukey biweight constant in robust standard deviations (4.685: 95% efficiency).
  double tukey_c = 4.685;
  /// Floor on the robust standard deviation of the residuals, in pixels.
  double min_residual_sigma_px = 0.05;
  /// Huber re-weighting iterations that start the robust line fit (from least squares).
  int huber_iterations = 3;
  /// Tukey re-weighting iterations of the robust line fit.
  int robust_iterations = 5;
  /// Measurement passes: the second searches again around the refined lines. Passes
  /// before the last take every other point (they only place the next search window).
  int passes = 2;
  /// Refinement is refused when a corner would move farther than this fraction of the
  /// mean side length (the lines locked onto something else).
  double max_corner_shift_fraction = 0.2;
  /// Band, in pixels, within which an edge point lies on a side's line for the one-sided
  /// search of fitEdgeLine: above the points' noise (≈0.1 px), below the narrowest stroke
  /// the strokes preset draws (0.3 module ≈ 0.6 px on the paper's 12 px markers).
  double edge_band_px = 0.4;
  /// fitEdgeLine's cost, in points, of each degree between a line and the direction the
  /// side is expected to have (its opposite side's): a straight stroke across a corner
  /// makes a line as good as the edge's clean part, but turned away from the square.
  double edge_direction_penalty_per_deg = 1.0;
};

/// A 2D line through `point` with unit `direction`.
struct Line2 {
  cv::Point2d point;
  cv::Point2d direction;
};

/// Sub-pixel points of the dark-to-bright edge along the side from `from` to `to`,
/// searched along `outward_normal` (unit, pointing from the dark side to the bright side).
/// With `along`, also where along the side each point lies (0 at `from`, 1 at `to`), and
/// with `sampled` the positions searched (found or not), in the same units.
std::vector<cv::Point2d> sideEdgePoints(const cv::Mat& grey, const cv::Point2d& from,
                                        const cv::Point2d& to, const cv::Point2d& outward_normal,
                                        double search_half_width_px,
                                        const CornerRefinerParams& params,
                                        std::vector<double>* along = nullptr,
                                        std::vector<double>* sampled = nullptr);

/// Robust total-least-squares line through points (Tukey-weighted IRLS from a Huber start).
/// Empty when fewer than params.min_points_per_side points keep a weight. With `weights`,
/// the final Tukey weight of each point (0: rejected as an outlier).
std::optional<Line2> fitLineRobust(const std::vector<cv::Point2d>& points,
                                   const CornerRefinerParams& params,
                                   std::vector<double>* weights = nullptr);

/// The line of one side of a dark square from its edge points, knowing that an object in
/// the bright margin can only move a point outward (along `outward_normal`): a dark stroke
/// touching the border hides the true edge and leaves the rising edge at the stroke's far
/// side. The robust fit (fitLineRobust) is kept unless, of its points, two or more lie inside
/// its line by more than half params.edge_band_px, two or more are rejected, two or more it
/// keeps lie outside it by more than half the band, or their scatter about it is more than
/// three times the points' own noise (σ from their second differences, which a line does
/// not change) and more than a fifth of the band: none of which the points' noise on a
/// straight edge often gives, while a stroke that pulls the line off the clean points, or
/// outnumbers them, or bends it smoothly along its run, gives one. The line is then, of
/// those through two of the points, the one with the most points on it (Tukey-weighted, with
/// for constant 3σ of the points' noise, between 0.375 band and the band), the fewest inside
/// it by more than the band and the smallest angle to `expected_direction` (unit; the
/// opposite side's), refitted (Tukey, as fitLineRobust) on the points within 1.5 times that
/// constant (at most the band) of it alone. The noise estimate takes the points as evenly
/// spaced along the side, as sideEdgePoints gives them but for the positions where it found
/// no edge. Same contract as fitLineRobust.
std::optional<Line2> fitEdgeLine(const std::vector<cv::Point2d>& points, const cv::Point2d& outward_normal,
                                 const cv::Point2d& expected_direction, const CornerRefinerParams& params,
                                 std::vector<double>* weights = nullptr);

/// Intersection of two lines; empty when they are (nearly) parallel.
std::optional<cv::Point2d> intersect(const Line2& l1, const Line2& l2);

/// Refined corners and how much each is worth.
struct RefinedCorners {
  std::array<cv::Point2f, 4> corners;
  /// Per corner, in [0, 1]: of the positions searched on the half of each of its two sides
  /// next to it, the fraction whose edge point the robust line kept; the smaller of the two
  /// sides. 1 where both edges are clean up to the corner; lower where a stroke, a shadow or
  /// the image border hides the edge near it, so that the corner is extrapolated from the
  /// clean part of the edges farther away.
  std::array<float, 4> confidence{};
};

/// Refines the four corners of a dark square on a bright background, given in clockwise
/// image order (y down). Returns the refined corners in the same order, or nothing when a
/// side has too few edge points or a corner would move too far.
std::optional<RefinedCorners> refineMarkerCorners(const cv::Mat& grey,
                                                  const std::array<cv::Point2f, 4>& corners,
                                                  const CornerRefinerParams& params = {});

}  // namespace airground::perception
