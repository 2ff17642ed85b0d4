#pragma once
// Stages 5-6 of the size-aware candidate pipeline (candidate_detector.h): a cleaned
// component's outer outlines, the quadrilateral each approximates (Douglas-Peucker, its
// sides refitted to the outline, or a robust four-line fit when that is no marker-sized
// quad), and the test that keeps the convex quads of side close to a away from the image
// border.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/perception/component_mask.h"

namespace airground::perception {

/// A convex quadrilateral that may be a marker.
struct MarkerCandidate {
  /// Corners of the outline, in pixels, in clockwise order as seen in the image (OpenCV's
  /// candidate order: y down, so cross((c1-c0),(c2-c0)) > 0); which corner is the
  /// marker's top-left is decided when decoding.
  std::array<cv::Point2f, 4> corners;
  /// The expected side a (pixels) of the scale that produced the candidate.
  double side_px = 0.0;
  /// A corner is closer to the image border than the stage's min_border_distance_px. The
  /// outline of a marker the border cuts follows the border, not the marker's edges, so
  /// such a candidate's own corners are not to be trusted: the detector keeps it only when
  /// the corner refiner measures all four sides and the refined corners lie in the image
  /// (RobustMarkerDetector), as a marker whose corner is a pixel from the border has them.
  bool near_image_border = false;
};

/// The candidate of a quad (four corners) found at the scale side_px: its corners in
/// clockwise image order (MarkerCandidate::corners).
MarkerCandidate clockwiseCandidate(const std::vector<cv::Point2f>& quad, double side_px);

/// The mean length of the quad's four sides (its perimeter over 4), in pixels.
double quadMeanSide(const std::array<cv::Point2f, 4>& quad);

/// Whether every corner of quad is at least distance_px inside an image of size.
bool insideImageBorder(const std::array<cv::Point2f, 4>& quad, cv::Size size, double distance_px);

/// Stage 5: outer contours of the mask, in image coordinates.
std::vector<std::vector<cv::Point>> extractOutlines(const ComponentMask& mask);

/// Stage 6's acceptance window: sides in [min_side_px, max_side_px], shortest/longest
/// side ≥ min_side_ratio.
struct QuadSideWindow {
  double min_side_px = 0.0;
  double max_side_px = 1e9;
  double min_side_ratio = 0.0;
};

/// Stage 5: the quadrilateral an outline approximates, or nothing. Douglas-Peucker with
/// tolerance epsilon_px, grown 1.5× at a time up to max_epsilon_px while the polygon has
/// more than four vertices; a marker-sized four-vertex polygon has its sides refitted
/// (refitQuadSides), since its vertices sit on corners the opening rounded off or on the
/// stub of a stroke; an outline that still does not reduce to four (a stroke that
/// survived the opening, a corner it cut), or whose quad is not marker-sized, is fitted
/// by fitQuadToOutline.
std::optional<std::vector<cv::Point2f>> approximateQuad(const std::vector<cv::Point>& outline,
                                                        double epsilon_px, double max_epsilon_px,
                                                        double inlier_px,
                                                        const QuadSideWindow& window = {});

/// Stage 5, robust variant: among the vertices of the outline's Douglas-Peucker polygon
/// (tolerance epsilon_px) and of its convex hull, the four that form a convex quad inside
/// the side window with the most outline points within inlier_px of its sides give four
/// sides (a dark blob or a stroke fused to the marker adds vertices and may hide a corner
/// inside the hull, never one of the polygon's); each side is refitted to the outline
/// points within inlier_px of it (Tukey-weighted, so what is left of a stroke does not
/// pull it) and adjacent sides are intersected.
std::optional<std::vector<cv::Point2f>> fitQuadToOutline(const std::vector<cv::Point>& outline,
                                                         double epsilon_px, double inlier_px,
                                                         const QuadSideWindow& window = {});

/// Stage 5: a quad's four sides refitted to the outline: each side's line is the robust
/// (Tukey-weighted, CornerRefinerParams' fit) line through the outline points within
/// inlier_px of it, its ends (10% each side, where corners are rounded) left out; corners
/// are the intersections of adjacent lines. Empty when a side has too few points.
std::optional<std::vector<cv::Point2f>> refitQuadSides(const std::vector<cv::Point>& outline,
                                                       const std::vector<cv::Point2f>& quad,
                                                       double inlier_px);

/// Stage 6: true for a convex quadrilateral whose four sides lie in
/// [min_side_px, max_side_px] and whose shortest/longest side ratio is ≥ min_side_ratio.
bool isMarkerQuad(const std::vector<cv::Point2f>& polygon, double min_side_px,
                  double max_side_px, double min_side_ratio);
bool isMarkerQuad(const std::vector<cv::Point2f>& polygon, const QuadSideWindow& window);

/// Why isMarkerQuad(polygon, window) refuses a polygon, in a few words ("not convex",
/// "side 12.3 px < 17.5", "sides 0.61 < 0.7"); empty when it accepts it. For debug output.
std::string quadRejection(const std::vector<cv::Point2f>& polygon, const QuadSideWindow& window);

}  // namespace airground::perception
