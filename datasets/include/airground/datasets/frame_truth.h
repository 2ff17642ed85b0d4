#pragma once
// A dataset's ground truth is the renderer's, frame by frame: the same records whether a
// frame was rendered now or read back from a dataset folder (truth_json.h).

#include "airground/render/ground_truth.h"

namespace airground::datasets {

using render::FrameTruth;
using render::MarkerTruth;
namespace perturbation = render::perturbation;

}  // namespace airground::datasets
