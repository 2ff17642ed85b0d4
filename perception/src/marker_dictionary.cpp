#include "airground/perception/marker_dictionary.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <utility>

#include <opencv2/core.hpp>

namespace airground::perception {
namespace {

struct NamedDictionary {
  const char* name;
  cv::aruco::PREDEFINED_DICTIONARY_NAME id;
};

// OpenCV 4.6's predefined dictionaries, named as its enum without the DICT_ prefix.
constexpr NamedDictionary kPredefined[] = {
    {"4X4_50", cv::aruco::DICT_4X4_50},
    {"4X4_100", cv::aruco::DICT_4X4_100},
    {"4X4_250", cv::aruco::DICT_4X4_250},
    {"4X4_1000", cv::aruco::DICT_4X4_1000},
    {"5X5_50", cv::aruco::DICT_5X5_50},
    {"5X5_100", cv::aruco::DICT_5X5_100},
    {"5X5_250", cv::aruco::DICT_5X5_250},
    {"5X5_1000", cv::aruco::DICT_5X5_1000},
    {"6X6_50", cv::aruco::DICT_6X6_50},
    {"6X6_100", cv::aruco::DICT_6X6_100},
    {"6X6_250", cv::aruco::DICT_6X6_250},
    {"6X6_1000", cv::aruco::DICT_6X6_1000},
    {"7X7_50", cv::aruco::DICT_7X7_50},
    {"7X7_100", cv::aruco::DICT_7X7_100},
    {"7X7_250", cv::aruco::DICT_7X7_250},
    {"7X7_1000", cv::aruco::DICT_7X7_1000},
    {"ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
};

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         upper(s.substr(s.size() - suffix.size())) == upper(suffix);
}

Result<int> readPositiveInt(const cv::FileStorage& fs, const std::string& path,
                            const std::string& field) {
  const cv::FileNode node = fs[field];
  if (node.empty()) return makeError(path + ": missing field '" + field + "'");
  if (!node.isInt() || static_cast<int>(node) < 0)
    return makeError(path + ": field '" + field + "' is not a non-negative integer");
  return static_cast<int>(node);
}

}  // namespace

std::vector<std::string> predefinedDictionaryNames() {
  std::vector<std::string> names;
  for (const NamedDictionary& d : kPredefined) names.emplace_back(d.name);
  return names;
}

Result<cv::Ptr<cv::aruco::Dictionary>> predefinedDictionary(const std::string& name) {
  std::string key = upper(name);
  if (key.rfind("DICT_", 0) == 0) key = key.substr(5);
  for (const NamedDictionary& d : kPredefined) {
    if (upper(d.name) == key) return cv::aruco::getPredefinedDictionary(d.id);
  }
  return makeError("unknown dictionary '" + name + "' (expected e.g. 4X4_50, ARUCO_ORIGINAL, "
                   "APRILTAG_36h11, or a dictionary file)");
}

Result<cv::Ptr<cv::aruco::Dictionary>> readDictionaryFile(const std::string& path) {
  if (!std::ifstream(path).good()) return makeError(path + ": cannot open dictionary file");
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_AUTO))
      return makeError(path + ": not a readable YAML dictionary file");
  } catch (const cv::Exception&) {
    return makeError(path + ": malformed dictionary file (YAML syntax)");
  }
  const Result<int> count = readPositiveInt(fs, path, "nmarkers");
  if (!count) return count.error();
  const Result<int> side = readPositiveInt(fs, path, "markersize");
  if (!side) return side.error();
  const Result<int> correction = readPositiveInt(fs, path, "maxCorrectionBits");
  if (!correction) return correction.error();
  if (*count == 0 || *side == 0)
    return makeError(path + ": fields 'nmarkers' and 'markersize' must be positive");

  const int bits = *side * *side;
  cv::Mat bytes;
  for (int i = 0; i < *count; ++i) {
    const std::string field = "marker_" + std::to_string(i);
    const cv::FileNode node = fs[field];
    if (node.empty()) return makeError(path + ": missing field '" + field + "'");
    if (!node.isString()) return makeError(path + ": field '" + field + "' is not a bit string");
    const std::string code = static_cast<std::string>(node);
    if (static_cast<int>(code.size()) != bits ||
        code.find_first_not_of("01") != std::string::npos)
      return makeError(path + ": field '" + field + "' must hold " + std::to_string(bits) +
                       " characters 0/1");
    cv::Mat marker(*side, *side, CV_8UC1);
    for (int k = 0; k < bits; ++k) marker.at<uchar>(k / *side, k % *side) = code[k] == '1';
    bytes.push_back(cv::aruco::Dictionary::getByteListFromBits(marker));
  }
  return cv::makePtr<cv::aruco::Dictionary>(bytes, *side, *correction);
}

Result<cv::Ptr<cv::aruco::Dictionary>> loadDictionary(const std::string& spec) {
  if (endsWith(spec, ".yml") || endsWith(spec, ".yaml") || std::ifstream(spec).good())
    return readDictionaryFile(spec);
  return predefinedDictionary(spec);
}

int markerWidthWithBorderBits(const cv::aruco::Dictionary& dictionary) {
  return dictionary.markerSize + 2;
}

}  // namespace airground::perception
