#pragma once
// Random synthetic frames for the presets of `airground dataset generate`: a scene, a camera
// pose and the optics, drawn from ranges kept in one PresetParams struct. Frame k of a
// generator depends only on (seed, k), so frames can be made in any order.
//
//   paper  — the reference experiment (paper sec. IV; issue 2's synthetic check): downward
//            camera 320×240, f = 256 px, 0.8–1.6 m, a few degrees of tilt, 10 cm DICT_4X4_50
//            markers with a 1.5-module white margin, dark curved strokes across the margin
//            on half of them (paper Fig. 6), dark distractor blobs, Gaussian blur
//            σ 0.4–0.9 px, noise σ 1–4 grey levels.
//   stress — wider altitude, tilt, blur, noise; lighting gradients, vignetting, soft
//            shadows, occluders, motion blur, lens distortion, markers cut by the image edge.
//   clean  — the paper camera and markers without strokes, blobs or heavy optics.
//   oblique — any view: a 640×480 camera (f = 520 px) aimed at the floor 0–70° from the
//            vertical, 0.3–5 m along its axis, markers anywhere in view, each subtending
//            3–15° (27–137 px head-on) whatever its distance (issue 12's any-view check;
//            give a 1920×1080 camera for the large frames).
//   strokes — the paper camera with the altitude unknown to the detector's caller and a
//            harder margin: every other marker stroked 1–4 times, 0.3–0.8 module wide,
//            curved, some ending on a corner of the black border, some crossing two sides;
//            markers tilted up to 25°.

#include <cstdint>
#include <random>
#include <vector>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"
#include "airground/render/scene.h"
#include "airground/render/scene_renderer.h"

namespace airground::render {

enum class Preset { Paper, Stress, Clean, Oblique, Strokes };

Result<Preset> parsePreset(const std::string& name);
std::string presetName(Preset preset);

struct Range {
  double min = 0.0, max = 0.0;
};

/// Every knob of the frame generator. Defaults are the paper preset; presetParams() sets
/// the others.
struct PresetParams {
  // Camera (used unless the caller gives its own).
  unsigned width = 320, height = 240;
  double focal_px = 256.0;
  double kud = 0.0;                  ///< ViSP radial distortion (0: none)
  // Camera pose.
  Range altitude_m{0.8, 1.6};
  double tilt_max_deg = 4.0;         ///< roll and pitch each uniform in ±this
  /// Oblique views (when view_tilt_deg.max > 0, instead of the altitude and tilt above):
  /// the optical axis makes an angle uniform in this range with the vertical and meets
  /// the floor this far (metres, along the axis) from the camera.
  Range view_tilt_deg{0.0, 0.0};
  Range view_distance_m{0.0, 0.0};
  // Markers.
  std::string dictionary = "4X4_50";
  double marker_side_m = 0.10;
  /// When max > 0, instead of marker_side_m: each marker's side subtends an angle uniform in
  /// this range (degrees) from the camera, whatever its distance (side = 2·r·tan(θ/2), r the
  /// camera-to-marker distance). The oblique preset uses it so that its view-angle bins
  /// measure the view angle, not the distance: at one fixed side, the markers near the top of
  /// a view tilted by 60° are 5 times farther than at its centre, and a few pixels wide.
  Range marker_angular_side_deg{0.0, 0.0};
  double margin_modules = 1.5;
  int markers_min = 1, markers_max = 4;
  double truncated_probability = 0.0;  ///< chance that a marker may be cut by the image edge
  // Strokes across the margin (paper Fig. 6).
  double stroke_probability = 0.5;   ///< fraction of markers with strokes
  int strokes_min = 1, strokes_max = 3;
  Range stroke_thickness_modules{0.3, 0.8};
  /// Chance that a stroke ends on a corner of the black border (where the corner refiner
  /// and the quad fit have the least clean edge), and that one stroke crosses two sides.
  double stroke_corner_probability = 0.0;
  double stroke_two_sides_probability = 0.0;
  // Floor.
  int supersampling = 2;             ///< RenderParams::supersampling of the frames
  double texels_per_pixel = 3.0;     ///< floor texture resolution, per pixel footprint
  double blobs_per_m2 = 25.0;
  Range blob_radius_m{0.006, 0.04};
  // Lighting and occlusion.
  double shadow_probability = 0.0;   ///< chance of a soft shadow patch per frame
  double occluder_probability = 0.0; ///< chance of an occluding plate over a marker
  double obstacle_probability = 0.0; ///< chance of a box standing in view
  Range illumination_gradient{0.0, 0.0};  ///< magnitude, random direction
  Range vignetting{0.0, 0.0};
  // Optics.
  Range blur_sigma_px{0.4, 0.9};
  Range noise_sigma{1.0, 4.0};
  double motion_probability = 0.0;
  Range speed_mps{0.0, 0.0};
  double exposure_s = 0.008;
};

PresetParams presetParams(Preset preset);

/// One frame to render: the scene, the exact camera and pose, the optics.
struct SyntheticFrame {
  Scene scene;
  vpHomogeneousMatrix iTc;
  vpCameraParameters cam;
  unsigned width = 320, height = 240;
  Optics optics;
  RenderParams render_params;

  RenderedFrame render() const;
};

class SyntheticFrameGenerator {
public:
  /// Fails when the dictionary is unknown.
  static Result<SyntheticFrameGenerator> create(PresetParams params, std::uint64_t seed);
  /// Same, with a given camera (its image size must be given too).
  static Result<SyntheticFrameGenerator> create(PresetParams params, std::uint64_t seed,
                                                const vpCameraParameters& cam, unsigned width,
                                                unsigned height);

  SyntheticFrame frame(std::uint64_t index) const;

  const vpCameraParameters& camera() const { return cam_; }
  const PresetParams& params() const { return params_; }

private:
  SyntheticFrameGenerator(PresetParams params, std::uint64_t seed, vpCameraParameters cam,
                          int dictionary_size);
  PresetParams params_;
  std::uint64_t seed_;
  vpCameraParameters cam_;
  int dictionary_size_;
};

/// How paperMarginStrokes draws its curves.
struct MarginStrokeStyle {
  double margin_modules = 1.5;       ///< width of the white margin the curves cross
  Range thickness_modules{0.3, 0.8};  ///< each curve's width, uniform in this range
  double corner_probability = 0.0;     ///< chance a curve starts on a corner of the border
  double two_sides_probability = 0.0;  ///< chance a curve runs round a corner onto the next side
};

/// `count` dark curves (quadratic Bézier, grey 15–50) of paper Fig. 6: each starts inside
/// the black border (0.15–0.5 module in), crosses the white margin and ends a module past
/// it, on a random side; in the marker frame (metres, x right, y up, origin at the centre)
/// of a marker of side `side_m` and module `module_m`. The frame presets and the twin's
/// `strokes` draw them.
std::vector<MarginStroke> paperMarginStrokes(std::mt19937_64& rng, int count, double side_m, double module_m,
                                             const MarginStrokeStyle& style);

/// The camera of a preset: px = py = focal_px, principal point at the image centre; with
/// kud, ViSP's kdu is fitted to its exact inverse (lens_distortion.h).
vpCameraParameters presetCamera(const PresetParams& params);

}  // namespace airground::render
