#pragma once
// Matches detections against rendered truth: recall, wrong ids and corner error.

#include <vector>

#include "airground/perception/marker_detection.h"
#include "synthetic_marker_scene.h"

namespace airground::perception::test {

struct DetectionScore {
  int clean_markers = 0, clean_found = 0;
  int perturbed_markers = 0, perturbed_found = 0;
  /// Detections that match no marker of their id (a wrong id or a false positive).
  int wrong = 0;
  double corner_sq_sum = 0.0;
  int corner_count = 0;

  double cleanRecall() const { return clean_markers ? double(clean_found) / clean_markers : 1.0; }
  double perturbedRecall() const {
    return perturbed_markers ? double(perturbed_found) / perturbed_markers : 1.0;
  }
  double cornerRms() const;
};

/// Adds one frame: a detection matches the marker of its id whose centre is within half a
/// side of its own; its corners are compared in order (the detector's corner 0 must be
/// the marker's top-left).
void scoreFrame(const Scene& scene, const std::vector<MarkerDetection>& detections,
                DetectionScore& score);

}  // namespace airground::perception::test
