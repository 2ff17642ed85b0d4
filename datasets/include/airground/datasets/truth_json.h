#pragma once
// Ground truth as JSON (one object per frame, one frame per line of ground_truth.jsonl).
// Numbers are written with the shortest representation that reads back to the same double,
// so writing then reading is exact.
//
//   {"frame": 0, "image": "images/000000.png",
//    "iTc": [16 numbers, row-major],
//    "conditions": {"blur_sigma_px": .., "noise_sigma": .., "motion_blur_px": ..,
//                   "illumination_gradient": ..},
//    "markers": [{"id": 7, "dictionary": "4X4_50", "side_m": 0.1,
//                 "corners": [[u, v] × 4 (TL, TR, BR, BL)],
//                 "cTm": [16], "iTm": [16], "fully_visible": true,
//                 "occluded_fraction": 0.0, "perturbations": ["strokes"]}]}

#include <string>

#include <nlohmann/json.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"
#include "airground/datasets/frame_truth.h"

namespace airground::datasets {

nlohmann::json toJson(const vpHomogeneousMatrix& M);
nlohmann::json toJson(const FrameTruth& truth);

/// Reads a frame's truth; errors name the field (e.g. "markers[1].corners: expected 4 [u, v]").
Result<FrameTruth> frameTruthFromJson(const nlohmann::json& j);
Result<vpHomogeneousMatrix> matrixFromJson(const nlohmann::json& j, const std::string& field);

}  // namespace airground::datasets
