#pragma once
// A scene for the synthetic camera: a flat floor (the plane z = 0 of the inertial frame I)
// with a procedural texture, paper markers lying on it, dark distractors, soft shadows, and
// obstacles that stand on it (or float above it, as occluders). All lengths in metres.
//
// Marker frame M (DESIGN.md): origin at the centre of the black square, x right, y up,
// z out of the marker. A marker lying on the floor has z_M = z_I, so its pose is a
// position on the floor and a yaw.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

namespace airground::render {

/// The look of the bare floor, generated as a sum of value-noise octaves over a base grey.
struct Floor {
  double x_min = -1.0, y_min = -1.0;  ///< extent of the textured region in I (metres)
  double x_max = 1.0, y_max = 1.0;
  double texel_m = 0.001;             ///< texture resolution (metres per texel)
  double base_grey = 150.0;           ///< mean grey level (0..255)
  /// Value-noise octaves: feature size (metres) and amplitude (grey levels, ±).
  struct Octave {
    double size_m;
    double amplitude;
  };
  std::vector<Octave> octaves = {{0.20, 25.0}, {0.04, 12.0}, {0.008, 8.0}, {0.002, 4.0}};
  double outside_grey = 150.0;        ///< grey of the floor outside [x_min,x_max]×[y_min,y_max]
  std::uint64_t seed = 1;             ///< seed of the noise
};

/// A dark pen stroke on a marker's paper, as a polyline in the marker frame (metres, z = 0).
struct MarginStroke {
  std::vector<cv::Point2d> points;  ///< the curve, finely sampled
  double thickness_m = 0.005;
  double grey = 30.0;
};

/// One printed marker: the black-bordered code grid, centred on a white paper margin.
struct SceneMarker {
  int id = 0;
  std::string dictionary = "4X4_50";  ///< name for the ground truth; the cells hold the code
  /// The code grid including its black border, one element per module, 0 = black,
  /// 255 = white; row 0 is the top (y_M > 0) of the marker, column 0 its left (x_M < 0).
  cv::Mat cells;
  double side_m = 0.1;           ///< outer side of the black border (the marker size)
  double margin_modules = 1.5;   ///< width of the white paper margin around it, in modules
  double paper_grey = 235.0;     ///< white of the paper and of the white cells
  double ink_grey = 20.0;        ///< black of the printed cells
  double x = 0.0, y = 0.0;       ///< centre on the floor, in I
  double yaw = 0.0;              ///< rotation about z_I of x_M from x_I (radians)
  /// A marker not flat on the floor (a curled or propped-up print): its paper turned by
  /// `tilt` (radians) about the axis through its centre that lies in its plane at
  /// `tilt_axis` (radians) from x_M, its centre z metres above the floor (restingHeight():
  /// the lowest point of the paper on the floor). All 0: flat, baked into the floor's
  /// texture; otherwise the renderer draws the paper as a textured plane of its own, over
  /// the floor and under every obstacle (no depth test between the two: an obstacle is
  /// drawn over a raised paper edge that stands in front of it), from its printed side
  /// only, and darkened by the floor's shadow straight below each point.
  double tilt = 0.0;
  double tilt_axis = 0.0;
  double z = 0.0;
  std::vector<MarginStroke> strokes;

  /// Pose of the marker in the inertial frame, ITM: translation (x, y, z), then the yaw
  /// about z_I, then the tilt about the axis.
  vpHomogeneousMatrix iTm() const;
  bool flat() const { return tilt == 0.0 && z == 0.0; }
  /// The centre's height at which the tilted paper's lowest point touches the floor
  /// (paperRestingHeight of its tilt, axis and paperHalfSideM()).
  double restingHeight() const;
  /// Side of one module (metres).
  double moduleM() const { return side_m / cells.cols; }
  /// Half side of the paper square, margin included (metres).
  double paperHalfSideM() const { return 0.5 * side_m + margin_modules * moduleM(); }
};

/// The height of the centre of a square paper of half side `half_side_m`, turned by `tilt`
/// about the in-plane axis at `tilt_axis` from its x axis, that rests on the floor by its
/// lowest point: sin|tilt|·h·(|cos tilt_axis| + |sin tilt_axis|). A point p of the paper
/// rises by sin(tilt)·(p·b), b the in-plane unit normal to the axis; the lowest point is the
/// corner that maximises |p·b| = h(|b_x| + |b_y|).
double paperRestingHeight(double tilt, double tilt_axis, double half_side_m);

/// A dark blob on the floor (not on the markers' paper): a filled ellipse.
struct DistractorBlob {
  double x = 0.0, y = 0.0;        ///< centre in I
  double radius_a = 0.02, radius_b = 0.01;  ///< semi-axes (metres)
  double angle = 0.0;             ///< orientation of axis a (radians)
  double grey = 40.0;
};

/// A soft shadow on the floor (cast by something out of view): the floor, the markers and
/// the blobs under it are multiplied by 1 − darkness, fading over `softness_m` at its rim.
struct ShadowPatch {
  double x = 0.0, y = 0.0;
  double radius_a = 0.2, radius_b = 0.1;
  double angle = 0.0;
  double darkness = 0.4;     ///< 0 = no shadow, 1 = black
  double softness_m = 0.03;  ///< standard deviation of the penumbra (metres)
};

/// A prism seen from above: a convex footprint (counter-clockwise in the xy plane of I)
/// extruded from z_bottom to z_top. z_bottom = 0 is a box standing on the floor; z_bottom
/// > 0 is a floating plate (an occluder between the camera and the floor).
struct Obstacle {
  std::vector<cv::Point2d> footprint;
  double z_bottom = 0.0;
  double z_top = 0.3;
  double grey = 90.0;  ///< grey of its top face; side faces are shaded darker
};

/// Directional light for obstacle shading and the shadows they cast.
struct Light {
  cv::Point3d direction{0.3, 0.2, -1.0};  ///< direction the light travels, in I
  double shadow_darkness = 0.35;          ///< darkness of the obstacles' cast shadows
  double shadow_softness_m = 0.02;        ///< penumbra (metres)
  bool obstacles_cast_shadows = true;
};

struct Scene {
  Floor floor;
  std::vector<SceneMarker> markers;
  std::vector<DistractorBlob> blobs;
  std::vector<ShadowPatch> shadows;
  std::vector<Obstacle> obstacles;
  Light light;
};

/// The 3D corners of the black square in the marker frame M, OpenCV order
/// (top-left, top-right, bottom-right, bottom-left): (∓s/2, ±s/2, 0).
std::array<cv::Point3d, 4> markerCornersInMarkerFrame(double side_m);

}  // namespace airground::render
