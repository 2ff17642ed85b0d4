#pragma once
// The printed code grid of a marker (its cells, black border included) for the renderer.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/core/result.h"

namespace airground::render {

/// Cells of marker `id` of an ArUco dictionary: a predefined name ("4X4_50", "DICT_4X4_50",
/// "APRILTAG_36h11", …) or a custom dictionary file (perception/marker_dictionary.h), one
/// element per module, 0 black / 255 white, with a one-module black border. Errors name the
/// dictionary or the id. AprilTag families are drawn as AprilTag draws them (OpenCV 4
/// turns them by 180°; perception's APRILTAG_* dictionaries turn them back).
Result<cv::Mat> arucoMarkerCells(const std::string& dictionary, int id);

/// Number of markers in that dictionary.
Result<int> arucoDictionarySize(const std::string& dictionary);

}  // namespace airground::render
