#pragma once
// Test-only renderer of the issue-2 synthetic check: a downward camera over a textured
// floor with dark distractor blobs and ArUco markers with a white margin, a few degrees of
// tilt, optional dark curved strokes that cross the margin and touch the black border
// (paper Fig. 6), Gaussian blur and noise. Rendered supersampled and area-averaged, so the
// projected corners are the exact truth in OpenCV's pixel convention (centre of pixel
// (0,0) at (0,0)).

#include <array>
#include <random>
#include <vector>

#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>

namespace airground::perception::test {

struct SceneOptions {
  int width = 320;
  int height = 240;
  double focal_px = 256.0;
  double marker_side_m = 0.10;
  double margin_modules = 1.5;  ///< white margin around the black border
  double depth_min_m = 0.8;
  double depth_max_m = 1.6;
  double max_tilt_deg = 5.0;
  double blur_sigma_min_px = 0.4;
  double blur_sigma_max_px = 0.9;
  double noise_sigma_min = 1.0;
  double noise_sigma_max = 4.0;
  int markers = 3;
  /// Probability that a marker gets 1-3 strokes (0.3-0.8 module thick).
  double stroke_probability = 0.5;
  int distractor_blobs = 8;
  int supersampling = 4;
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
  std::vector<SceneMarker> markers;
};

/// Renders one frame; all randomness comes from rng. Marker ids are drawn from the
/// dictionary without repetition within a frame.
Scene renderScene(const cv::aruco::Dictionary& dictionary, const SceneOptions& options,
                  std::mt19937_64& rng);

}  // namespace airground::perception::test
