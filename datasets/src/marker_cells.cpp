#include "airground/datasets/marker_cells.h"

#include <algorithm>
#include <utility>

#include <opencv2/aruco.hpp>

namespace airground::datasets {
namespace {

const std::vector<std::pair<std::string, int>>& dictionaries() {
  static const std::vector<std::pair<std::string, int>> names = {
      {"4X4_50", cv::aruco::DICT_4X4_50},       {"4X4_100", cv::aruco::DICT_4X4_100},
      {"4X4_250", cv::aruco::DICT_4X4_250},     {"4X4_1000", cv::aruco::DICT_4X4_1000},
      {"5X5_50", cv::aruco::DICT_5X5_50},       {"5X5_100", cv::aruco::DICT_5X5_100},
      {"5X5_250", cv::aruco::DICT_5X5_250},     {"5X5_1000", cv::aruco::DICT_5X5_1000},
      {"6X6_50", cv::aruco::DICT_6X6_50},       {"6X6_100", cv::aruco::DICT_6X6_100},
      {"6X6_250", cv::aruco::DICT_6X6_250},     {"6X6_1000", cv::aruco::DICT_6X6_1000},
      {"7X7_50", cv::aruco::DICT_7X7_50},       {"7X7_100", cv::aruco::DICT_7X7_100},
      {"7X7_250", cv::aruco::DICT_7X7_250},     {"7X7_1000", cv::aruco::DICT_7X7_1000},
      {"ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
      {"APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
      {"APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
      {"APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
      {"APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11}};
  return names;
}

Result<cv::Ptr<cv::aruco::Dictionary>> find(const std::string& name) {
  const std::string key = name.rfind("DICT_", 0) == 0 ? name.substr(5) : name;
  for (const auto& [n, value] : dictionaries())
    if (n == key) return cv::aruco::getPredefinedDictionary(value);
  return makeError("unknown dictionary '" + name + "'");
}

}  // namespace

Result<cv::Mat> arucoMarkerCells(const std::string& dictionary, int id) {
  auto dict = find(dictionary);
  if (!dict) return dict.error();
  const int count = (*dict)->bytesList.rows;
  if (id < 0 || id >= count)
    return makeError("marker id " + std::to_string(id) + " is not in dictionary '" + dictionary +
                     "' (0.." + std::to_string(count - 1) + ")");
  const int n = (*dict)->markerSize + 2;
  cv::Mat cells;
  (*dict)->drawMarker(id, n, cells, 1);  // one pixel per module
  return cells;
}

Result<int> arucoDictionarySize(const std::string& dictionary) {
  auto dict = find(dictionary);
  if (!dict) return dict.error();
  return (*dict)->bytesList.rows;
}

std::vector<std::string> arucoDictionaryNames() {
  std::vector<std::string> out;
  for (const auto& entry : dictionaries()) out.push_back(entry.first);
  return out;
}

}  // namespace airground::datasets
