#include "airground/datasets/marker_cells.h"

#include <algorithm>
#include <cctype>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include "airground/perception/marker_dictionary.h"

namespace airground::datasets {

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
  // OpenCV 4's AprilTag dictionaries draw each tag turned by 180° from the AprilTag images
  // (fixed in OpenCV 5, opencv/opencv#28823): turn it back, so that the rendered tag is the
  // real one and its corners TL, TR, BR, BL are AprilTag's own.
  std::string key = dictionary;
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::toupper(c); });
  if (key.rfind("DICT_", 0) == 0) key = key.substr(5);
  if (key.rfind("APRILTAG_", 0) == 0) cv::rotate(cells, cells, cv::ROTATE_180);
  return cells;
}

Result<int> arucoDictionarySize(const std::string& dictionary) {
  auto dict = perception::loadDictionary(dictionary);
  if (!dict) return dict.error();
  return (*dict)->bytesList.rows;
}

}  // namespace airground::datasets
