#include "airground/render/marker_cells.h"

#include <algorithm>
#include <cctype>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include "airground/perception/marker_dictionary.h"

namespace airground::render {

Result<cv::Mat> arucoMarkerCells(const std::string& dictionary, int id) {
  auto dict = perception::loadDictionary(dictionary);
  if (!dict) return dict.error();
  const int count = (*dict)->bytesList.rows;
  if (id < 0 || id >= count)
    return makeError("marker id " + std::to_string(id) + " is not in dictionary '" + dictionary +
                     "' (0.." + std::to_string(count - 1) + ")");
  const int n = (*dict)->markerSize + 2;
  cv::Mat cells;
  (*dict)->drawMarker(id, n, cells, 1);  // one pixel per module, one-module black border
  // perception's APRILTAG_* dictionaries hold AprilTag's own codes (OpenCV 4's are turned by
  // 180°, see predefinedDictionary): the tag drawn is the real one, its corners TL, TR, BR,
  // BL AprilTag's own.
  return cells;
}

Result<int> arucoDictionarySize(const std::string& dictionary) {
  auto dict = perception::loadDictionary(dictionary);
  if (!dict) return dict.error();
  return (*dict)->bytesList.rows;
}

}  // namespace airground::render
