#pragma once
// The knobs of the size-aware candidate pipeline (candidate_detector.h), with their
// defaults in one place, as AprilTag keeps its detector's in apriltag_detector_create. The
// stages' files (threshold_components.h, component_mask.h, quad_fit.h, candidate_scales.h)
// take plain values; candidate_scales.h turns these parameters into them, scale by scale.

namespace airground::perception {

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
  /// Stage 5. An outline of more points than this many perimeters of the scale's largest
  /// side (4 × its window's max_side_px) is no quad of that scale and is not fitted: the
  /// fit costs its length times its vertices. Measured: the outlines that gave a quad
  /// reached 2.9 perimeters on the synthetic sets (`strokes` 80 and 400, `paper` 500,
  /// `oblique` 100, both modes) and 9.2 on the 1 100 real images of opencv-doc and
  /// visp-images-data; a 38×3449 stripe image the robust_raw_image fuzzer found gave, at a
  /// side of 6 px, a 7 000-point outline whose fit took 1.4 s.
  double max_outline_perimeters = 16.0;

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
  /// when a range of sides is searched). 0.5: a marker seen at up to 60° from head-on
  /// (cos 60°), whose outline a stroke may shorten further; 0.7 lost 2.5 points of the
  /// stroked markers on the `strokes` preset (dataset eval, 400 frames, seed 1).
  double min_side_ratio = 0.5;
  /// Stage 6. Quads with a corner closer than this to the image border are flagged
  /// (MarkerCandidate::near_image_border; OpenCV drops them: minDistanceToBorder, 3 px): a
  /// marker the border cuts has an outline that follows the border, not its edges, and its
  /// corners and pose would be wrong; the detector keeps such a candidate only on corners
  /// the refiner measured on all four sides.
  double min_border_distance_px = 3.0;
};

}  // namespace airground::perception
