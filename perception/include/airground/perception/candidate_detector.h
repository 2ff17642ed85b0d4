#pragma once
// The robust marker-candidate pipeline of the reference paper (section III.A.3): knowing
// the side a = f·d/z a marker has in the image, find the dark square outlines of side
// close to a even when dark objects thinner than a module (a/b) touch the marker's white
// margin, the case where the classic ArUco pipeline (Garrido-Jurado et al. 2014) fails.
//
//   grey ─► thresholdDarkAdaptive ─► labelDarkComponents ─► selectComponentsOfMarkerSize
//        ─► (per component, in its own ROI) cleanComponentMask ─► extractOutlines
//        ─► approximateQuad ─► isMarkerQuad ─► MarkerCandidate
//
// What does not depend on the scale a runs once per image (threshold, labelling) or once
// per component (isolating it, finding its holes); only hole filling, the opening and
// what follows run per scale.
//
// Each stage is a public function so it can be tested and timed alone; detectCandidates()
// chains them. All functions are free of globals and allocate their own buffers, so they
// may run concurrently on different images.

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace airground::perception {

/// Expected side of a marker in the image, in pixels: a = f·d/z (paper, section III.A.3),
/// for a camera looking straight down at the ground plane.
/// @param focal_px      focal length f in pixels
/// @param marker_side_m side d of the marker's black square, in metres
/// @param altitude_m    distance z from the camera to the ground, in metres (> 0)
double expectedMarkerSidePx(double focal_px, double marker_side_m, double altitude_m);

/// Range of marker sides searched, in pixels (min_px ≤ max_px, both > 0).
struct MarkerSideRange {
  double min_px = 0.0;
  double max_px = 0.0;
};

/// Every knob of the candidate pipeline, with its default.
struct RobustCandidateParams {
  /// Marker sides to look for. With min_px == max_px (a known altitude) the pipeline runs
  /// once with a = min_px; with a range (altitude unknown) it runs at a few scales a_k
  /// spaced so that the side tolerance windows [a_k(1-t), a_k(1+t)] cover the range.
  MarkerSideRange side_px{16.0, 32.0};
  /// b: the marker's width in bits including its black border (6 for DICT_4X4_*).
  int marker_bits = 6;

  /// Stage 1. Local-mean window, in modules (a/b) of the smallest scale; rounded to an odd
  /// number of pixels ≥ 3. A few modules: wide enough to see the white margin next to the
  /// one-module black border, small enough to follow illumination changes.
  double threshold_window_modules = 3.0;
  /// Stage 1. A pixel is dark when it is this many grey levels below its local mean.
  /// OpenCV's detector uses 7; here it is higher because next to a marker's bright margin
  /// the local mean rises and a mid-grey floor would read dark at 7, joining the floor to
  /// any stroke that touches the border. Printed black is far below either.
  double threshold_offset = 20.0;

  /// Stage 3. Components with fewer pixels than this fraction of a_min² are dropped. The
  /// black border alone covers 4(b-1)/b² of a² (0.56 for b = 6), so 0.2 is "far below".
  double min_area_fraction = 0.2;

  /// Stage 4. Closing disk diameter in modules. The paper closes with 2a/b to fill the
  /// white code cells; here fill_holes does that exactly, and a closing would also bridge
  /// the gap between a stroke and the border (or two strokes) into a solid wedge the
  /// opening cannot remove, so the default is 0 (no closing). Set 2 for the paper's step.
  double closing_diameter_modules = 0.0;
  /// Stage 4. Opening disk diameter in modules (paper: a/b): removes dark objects thinner
  /// than the disk that touch the marker. 1.5 rather than 1: the threshold widens a dark
  /// stroke by its blur, so a 0.8-module stroke reads about one module wide. On the solid
  /// (hole-filled) square a wider disk only rounds the corners, which stage 5 absorbs.
  double opening_diameter_modules = 1.5;
  /// Stage 4. Fill the holes of the component before the opening, so the opening sees a
  /// solid square: the one-module border next to white code cells is otherwise as thin as
  /// the disk and breaks.
  bool fill_holes = true;
  /// Stage 4. Only holes whose bounding box is at most ((b-2)·√2 + this) modules wide and
  /// high are filled: the code cells at any rotation, not the white margin. The threshold
  /// can read the floor just outside a bright margin as a dark ring; a stroke joining that
  /// ring to the border would otherwise turn margin and marker into one solid blob.
  double fill_hole_slack_modules = 1.0;
  /// Stage 4. Only holes walled off from the outside by at least this many modules of dark
  /// pixels are filled (holeWallThickness). A code cell is enclosed by the one-module black
  /// border; a piece of white margin cut off by strokes is enclosed on its outer side only
  /// by the thin dark ring the threshold reads on the floor next to the bright margin.
  /// Filling such a piece turns margin, ring and strokes into a solid blob the opening
  /// cannot remove (paper Fig. 6 strokes); left open, the opening removes ring and strokes.
  /// Measured on a 500-frame paper set: code-cell walls ≥ 0.45 module (a 3 px border
  /// blurred by σ 0.8 reads 1.4 px), margin-piece walls ≤ 0.3 module for 71 of 81.
  double min_hole_wall_modules = 0.4;

  /// Stages 4-5 shortcut: a component whose hole-filled outline already is a marker-sized
  /// quad (at the scale its perimeter suggests) is taken as it is, without the per-scale
  /// opening, which would return the same quad with rounded corners. Strokes and blobs
  /// make the outline something else, and the component then goes through every scale.
  bool take_clean_quads_directly = true;

  /// Stage 5. Douglas-Peucker tolerance of the polygon approximation, as a fraction of a
  /// (OpenCV's detector uses 3% of the perimeter, i.e. 0.12a): absorbs the corners the
  /// opening rounds off; the corner refiner measures the true corners afterwards.
  double polygon_epsilon_fraction = 0.12;
  /// Stage 5. An outline that does not reduce to four vertices at that tolerance is
  /// approximated again with a tolerance 1.5× larger, up to this fraction of a: what is
  /// left of a stroke or a corner cut by the opening then no longer counts as a vertex.
  double polygon_epsilon_max_fraction = 0.2;
  /// Stage 5. Outline points within this many modules of a side of the robust quad fit
  /// (fitQuadToOutline) take part in refitting that side.
  double quad_fit_inlier_modules = 1.0;

  /// Stage 6. Relative tolerance t on each side length: sides within [a(1-t), a(1+t)]. It
  /// covers the altitude error, a few degrees of tilt and the spacing of the scales.
  double side_tolerance = 0.25;
  /// Spacing of the scales when a range is searched: neighbouring scales differ by the
  /// factor (1+s)/(1-s). Finer than side_tolerance because the morphology is sized by the
  /// scale: a disk sized for a 30% larger marker eats a small marker's corners.
  double scale_spacing = 0.1;
  /// Stage 6. Slack added to both ends of that window, in pixels: contour pixel centres
  /// sit half a pixel inside each edge and the opening cuts the corners, so an outline's
  /// sides measure up to about 2 px less than the marker's.
  double side_slack_px = 2.0;
  /// Stage 6. Smallest accepted ratio of shortest to longest side (rejects thin shapes
  /// when a range of sides is searched).
  double min_side_ratio = 0.7;
  /// Stage 6. Quads with a corner closer than this to the image border are dropped (as
  /// OpenCV's minDistanceToBorder, 3 px): a marker the border cuts has an outline that
  /// follows the border, not its edges, and its corners and pose would be wrong.
  double min_border_distance_px = 3.0;
};

/// Whether every corner of quad is at least distance_px inside an image of size.
bool insideImageBorder(const std::array<cv::Point2f, 4>& quad, cv::Size size, double distance_px);

/// A convex quadrilateral that may be a marker.
struct MarkerCandidate {
  /// Corners of the outline, in pixels, in clockwise order as seen in the image (OpenCV's
  /// candidate order: y down, so cross((c1-c0),(c2-c0)) > 0); which corner is the
  /// marker's top-left is decided when decoding.
  std::array<cv::Point2f, 4> corners;
  /// The expected side a (pixels) of the scale that produced the candidate.
  double side_px = 0.0;
};

/// Stage 1: adaptive threshold with a box-mean window; dark pixels become 255, others 0.
/// @param window_px odd, ≥ 3
cv::Mat thresholdDarkAdaptive(const cv::Mat& grey, int window_px, double offset);

/// Stage 2 output: the labelled image and, per label, its bounding box and area
/// (8-connectivity, label 0 the background; the statistics of cv::connectedComponentsWithStats
/// for labels ≥ 1, zero for the background).
struct DarkComponents {
  cv::Mat labels;  ///< CV_32S
  cv::Mat stats;   ///< CV_32S, rows = number of labels, columns cv::CC_STAT_*
  int count() const { return stats.rows; }
  cv::Rect box(int label) const;
  int area(int label) const;
};

/// Stage 2: labels the 8-connected dark components of a binary image.
DarkComponents labelDarkComponents(const cv::Mat& dark);

/// Stage 3: labels whose area is at least min_area_px and whose bounding box is at least
/// min_extent_px in both directions (a component smaller than the marker cannot hold it).
std::vector<int> selectComponentsOfMarkerSize(const DarkComponents& components,
                                              double min_area_px, double min_extent_px);

/// Stage 4 output: a component's cleaned mask in its own ROI.
struct ComponentMask {
  cv::Mat mask;       ///< CV_8U, 255 inside
  cv::Point offset;   ///< image position of mask pixel (0,0)
};

/// Rounds a disk diameter in pixels to the odd kernel size OpenCV needs (≥ 1), so that the
/// structuring element is centred on its anchor and the result is not shifted.
int oddKernelSize(double diameter_px);

/// Stage 4: one component alone (other labels in its box are ignored, so components never
/// merge), in its bounding box grown by margin_px on each side (background).
ComponentMask isolateComponent(const DarkComponents& components, int label, int margin_px);

/// Stage 4: the holes of a mask (background regions enclosed by it), as the contours of
/// cv::findContours(RETR_CCOMP) that have a parent, with the larger side of each hole's
/// bounding box in pixels.
struct MaskHoles {
  std::vector<std::vector<cv::Point>> outer;  ///< the outer outlines, found on the way
  std::vector<std::vector<cv::Point>> contours;
  std::vector<int> extent_px;
};
MaskHoles findHoles(const cv::Mat& mask);

/// Stage 4: removes from `holes` (found on `mask`) those no larger than max_extent_px (the
/// ones that may be filled) whose wall to the outside is thinner than min_wall_px
/// (holeWallThickness): they are open to the outside through a wall the opening removes,
/// not enclosed (RobustCandidateParams::min_hole_wall_modules). Nothing when min_wall_px ≤ 0.
void dropThinWalledHoles(const cv::Mat& mask, MaskHoles& holes, double min_wall_px,
                         double max_extent_px);

/// Stage 4: per hole of `holes` (found on `mask`), the thickness in pixels of the mask's
/// thinnest wall between the hole and the outside: the smallest Euclidean distance to the
/// outside (other holes counted as inside) of the mask pixels that bound the hole; 1 for a
/// wall one pixel thick.
std::vector<double> holeWallThickness(const cv::Mat& mask, const MaskHoles& holes);

/// Stage 4: sets the mask inside every hole whose extent is at most max_extent_px.
void fillHoles(cv::Mat& mask, const MaskHoles& holes, double max_extent_px);

/// Stage 4: isolateComponent with a margin that keeps the closing away from the ROI edge,
/// then a closing with a disk of closing_px (none when ≤ 1), filling of the holes no
/// larger than max_hole_extent_px (none when ≤ 0) and walled off by at least
/// min_hole_wall_px, and an opening with a disk of opening_px (none when ≤ 1). Diameters
/// are odd kernel sizes (oddKernelSize).
ComponentMask cleanComponentMask(const DarkComponents& components, int label, int closing_px,
                                 int opening_px, double max_hole_extent_px,
                                 double min_hole_wall_px = 0.0);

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

/// The sides a_k at which the pipeline runs for a range (one scale when the range is a
/// single value), geometric with ratio (1+s)/(1-s) so the windows [a_k(1-s), a_k(1+s)]
/// tile the range.
std::vector<double> candidateScales(const MarkerSideRange& range, double spacing);

/// Whether a candidate is a marker (e.g. it decodes); see detectCandidates.
using MarkerCheck = std::function<bool(const MarkerCandidate&)>;

/// The whole pipeline on a grey (CV_8U) image. Returns quads in clockwise image order;
/// an outline found at several scales is returned once per scale (the decoder's caller
/// removes duplicates).
/// @param is_marker optional: called on each clean quad (a component whose outline is a
///   marker quad as it is, taken without the per-scale morphology) before the per-scale
///   search; the components inside a quad it confirms are not searched, since markers do
///   not nest (they are its code cells, or pieces of its border). The confirmed quads are
///   still returned.
std::vector<MarkerCandidate> detectCandidates(const cv::Mat& grey,
                                              const RobustCandidateParams& params,
                                              const MarkerCheck& is_marker = {});

}  // namespace airground::perception
