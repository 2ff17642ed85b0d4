#pragma once
// Test frames of a downward camera over a textured floor with dark distractor blobs and
// ArUco markers with a white margin, optional dark curved strokes across the margin that
// touch the black border (paper Fig. 6), Gaussian blur and noise: the renderer's paper
// preset (render/, the frames every other part of the project draws), with the options
// below, and each marker's truth in the form these tests use. The corners are the exact
// projections of the markers' 3D corners (pixel centres at integer coordinates).

#include <array>
#include <random>
#include <vector>

#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>

namespace airground::perception::test {

struct SceneOptions {
  int width = 320;
  int height = 240;
  double focal_px = 256.0;  ///< principal point at the image centre, (w − 1)/2, (h − 1)/2
  double marker_side_m = 0.10;
  double margin_modules = 1.5;  ///< white margin around the black border
  double depth_min_m = 0.8;     ///< the camera's altitude over the floor
  double depth_max_m = 1.6;
  double max_tilt_deg = 5.0;    ///< the camera's roll and pitch, each within ±this
  double blur_sigma_min_px = 0.4;
  double blur_sigma_max_px = 0.9;
  double noise_sigma_min = 1.0;
  double noise_sigma_max = 4.0;
  int markers = 3;
  /// Probability that a marker gets 1-3 strokes (0.3-0.8 module thick).
  double stroke_probability = 0.5;
};

struct SceneMarker {
  int id = -1;
  /// True corners in OpenCV's marker order (TL, TR, BR, BL), pixels.
  std::array<cv::Point2f, 4> corners;
  bool perturbed = false;  ///< carries strokes
  double side_px = 0.0;    ///< f·d/z at the marker's depth
  cv::Matx33d R;           ///< true pose CTM: rotation…
  cv::Vec3d t;             ///< …and translation (m)
};

struct Scene {
  cv::Mat image;  ///< CV_8U grey
  std::vector<SceneMarker> markers;  ///< the markers wholly in view
};

/// Renders one frame of `dictionary` (a predefined OpenCV dictionary); the frame's seed is
/// drawn from rng.
Scene renderScene(const cv::aruco::Dictionary& dictionary, const SceneOptions& options,
                  std::mt19937_64& rng);

}  // namespace airground::perception::test
