#pragma once
// Loaders for the dataset layouts `airground dataset eval` reads:
//  - the airground format (a folder with dataset.yaml; dataset_format.h);
//  - ViSP's AprilTag benchmark (visp-images-data: AprilTag/benchmark/640x480): one image
//    per family, tag<NN>_<MM>_640x480.png, five tags (ids 0–4) in each, their poses in
//    cMo_<id>.txt (vpHomogeneousMatrix::load) and corners in corners_tag<NN>_<MM>.txt
//    ("id u0 v0 u1 v1 u2 v2 u3 v3", ViSP's corner order BL, BR, TR, TL); camera px = py =
//    700, u0 = 320, v0 = 240; tags 0–2 are 0.25 m wide (white border included), 3–4 half
//    that, the black square a family-dependent fraction of it (ViSP's test);
//  - a plain folder of images (png, jpg, pgm, …), sorted by name, without ground truth.

#include <string>
#include <vector>

#include "airground/core/result.h"
#include "airground/datasets/dataset.h"

namespace airground::datasets {

Result<Dataset> readVispAprilTagBenchmark(const std::string& dir);
Result<Dataset> readImageFolder(const std::string& dir);

/// The image files (png, jpg, pgm, …) directly in dir, sorted by name; fails when there are none.
Result<std::vector<std::string>> listImages(const std::string& dir);

/// Picks the layout from the folder's content: dataset.yaml → airground, cMo_0.txt → ViSP
/// benchmark, otherwise a folder of images.
Result<Dataset> loadDataset(const std::string& dir);

}  // namespace airground::datasets
