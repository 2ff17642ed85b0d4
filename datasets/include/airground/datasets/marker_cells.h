#pragma once
// The printed code grid of a marker (its cells, black border included) for the renderer.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/core/result.h"

namespace airground::datasets {

/// Cells of marker `id` of an OpenCV predefined ArUco dictionary named like "4X4_50"
/// (also accepted: "DICT_4X4_50", "ARUCO_ORIGINAL", "APRILTAG_36h11"), one element per
/// module, 0 black / 255 white, with a one-module black border. Errors name the dictionary
/// or the id.
Result<cv::Mat> arucoMarkerCells(const std::string& dictionary, int id);

/// Number of markers in that dictionary.
Result<int> arucoDictionarySize(const std::string& dictionary);

/// The names accepted by arucoMarkerCells.
std::vector<std::string> arucoDictionaryNames();

}  // namespace airground::datasets
