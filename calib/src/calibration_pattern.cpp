#include "airground/calib/calibration_pattern.h"

#include <array>
#include <cmath>
#include <utility>

namespace airground::calib {

namespace {

const std::array<std::pair<const char*, cv::aruco::PREDEFINED_DICTIONARY_NAME>, 21> kDictionaries{{
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},       {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250},     {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50},       {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},     {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50},       {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250},     {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},       {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250},     {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
}};

}  // namespace

Result<PatternKind> parsePatternKind(const std::string& name) {
  if (name == "chessboard") return PatternKind::chessboard;
  if (name == "circles") return PatternKind::circles;
  if (name == "charuco") return PatternKind::charuco;
  return makeError("--pattern: '" + name + "' is not one of chessboard, circles, charuco");
}

std::string patternKindName(PatternKind kind) {
  switch (kind) {
    case PatternKind::chessboard: return "chessboard";
    case PatternKind::circles: return "circles";
    case PatternKind::charuco: return "charuco";
  }
  return "chessboard";
}

Result<cv::Ptr<cv::aruco::Dictionary>> arucoDictionary(const std::string& name) {
  for (const auto& [known, id] : kDictionaries) {
    if (name == known) return cv::aruco::getPredefinedDictionary(id);
  }
  return makeError("--dict: '" + name + "' is not an OpenCV ArUco dictionary (e.g. DICT_4X4_50)");
}

Status validatePattern(const PatternSpec& spec) {
  const int min_side = spec.kind == PatternKind::charuco ? 3 : 2;
  if (spec.cols < min_side || spec.rows < min_side) {
    return makeError("--cols/--rows: " + patternKindName(spec.kind) + " needs at least " +
                     std::to_string(min_side) + " x " + std::to_string(min_side) + ", got " +
                     std::to_string(spec.cols) + " x " + std::to_string(spec.rows));
  }
  if (!(spec.square_m > 0.0) || !std::isfinite(spec.square_m)) return makeError("--square: must be a positive length in metres");
  if (spec.kind == PatternKind::charuco) {
    if (!(spec.marker_m > 0.0) || spec.marker_m >= spec.square_m) {
      return makeError("--marker: charuco needs a marker side in metres, smaller than --square");
    }
    auto dictionary = arucoDictionary(spec.dictionary);
    if (!dictionary) return dictionary.error();
    const int markers = (spec.cols * spec.rows) / 2;
    if ((*dictionary)->bytesList.rows < markers) {
      return makeError("--dict: " + spec.dictionary + " has " +
                       std::to_string((*dictionary)->bytesList.rows) + " markers, the board needs " +
                       std::to_string(markers));
    }
  }
  return okStatus();
}

cv::Ptr<cv::aruco::CharucoBoard> makeCharucoBoard(const PatternSpec& spec) {
  return cv::aruco::CharucoBoard::create(spec.cols, spec.rows, static_cast<float>(spec.square_m),
                                         static_cast<float>(spec.marker_m),
                                         arucoDictionary(spec.dictionary).value());
}

cv::Size patternGridSize(const PatternSpec& spec) {
  if (spec.kind == PatternKind::charuco) return {spec.cols - 1, spec.rows - 1};
  return {spec.cols, spec.rows};
}

std::vector<cv::Point3f> patternPoints(const PatternSpec& spec) {
  const cv::Size grid = patternGridSize(spec);
  // Charuco corners sit one square in from the board's outer corner (cv::aruco's frame).
  const double offset = spec.kind == PatternKind::charuco ? spec.square_m : 0.0;
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<size_t>(grid.area()));
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      points.emplace_back(static_cast<float>(offset + c * spec.square_m),
                          static_cast<float>(offset + r * spec.square_m), 0.0f);
    }
  }
  return points;
}

cv::Rect2d patternExtent(const PatternSpec& spec) {
  const double s = spec.square_m;
  switch (spec.kind) {
    case PatternKind::chessboard: return {-s, -s, (spec.cols + 1) * s, (spec.rows + 1) * s};
    case PatternKind::circles: return {-0.5 * s, -0.5 * s, spec.cols * s, spec.rows * s};
    case PatternKind::charuco: return {0.0, 0.0, spec.cols * s, spec.rows * s};
  }
  return {};
}

}  // namespace airground::calib
