#include "airground/perception/marker_dictionary.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/core/version.hpp>

#include "airground/core/yaml_reader.h"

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

// The ranges of docs/perception.md: OpenCV's predefined dictionaries go up to 7x7 bits and
// 1024 markers; a custom one may be larger, within these.
constexpr long long kMaxMarkers = 100000, kMaxMarkerBits = 16;

cv::Ptr<cv::aruco::Dictionary> readDictionary(YamlMap top) {
  const long long count = top.integer("nmarkers", 1, kMaxMarkers);
  const int side = static_cast<int>(top.integer("markersize", 1, kMaxMarkerBits));
  const int correction = static_cast<int>(top.integer("maxCorrectionBits", 0, side * side));
  const int bits = side * side;
  cv::Mat bytes;
  for (long long i = 0; i < count; ++i) {
    const std::string field = "marker_" + std::to_string(i);
    const YamlNode node = top.get(field);
    const std::string code = node.string();
    if (static_cast<int>(code.size()) != bits || code.find_first_not_of("01") != std::string::npos)
      node.fail("must hold " + std::to_string(bits) + " characters 0/1");
    cv::Mat marker(side, side, CV_8UC1);
    for (int k = 0; k < bits; ++k) marker.at<uchar>(k / side, k % side) = code[static_cast<std::size_t>(k)] == '1';
    bytes.push_back(cv::aruco::Dictionary::getByteListFromBits(marker));
  }
  top.finish();  // a marker_N beyond nmarkers or a misspelt field
  return cv::makePtr<cv::aruco::Dictionary>(bytes, side, correction);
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
    if (upper(d.name) != key) continue;
    cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(d.id);
#if CV_VERSION_MAJOR < 5
    // OpenCV 4's AprilTag dictionaries hold each tag's code turned by 180° from AprilTag's own
    // (fixed in OpenCV 5, opencv/opencv#28823): a real tag then reads with its corners and
    // pose turned by 180°. Turn every code back, so that OpenCV's detector and ours report
    // AprilTag's corners (TL, TR, BR, BL of the tag as AprilTag draws it) and drawMarker
    // draws the real tag. Done once per call; the 587 codes of 36h11 take well under 1 ms.
    if (key.rfind("APRILTAG_", 0) == 0) {
      const cv::Ptr<cv::aruco::Dictionary> opencv = dictionary;
      cv::Mat bytes;
      for (int id = 0; id < opencv->bytesList.rows; ++id) {
        cv::Mat bits = cv::aruco::Dictionary::getBitsFromByteList(opencv->bytesList.row(id), opencv->markerSize);
        cv::rotate(bits, bits, cv::ROTATE_180);
        bytes.push_back(cv::aruco::Dictionary::getByteListFromBits(bits));
      }
      dictionary = cv::makePtr<cv::aruco::Dictionary>(bytes, opencv->markerSize, opencv->maxCorrectionBits);
    }
#endif
    return dictionary;
  }
  return makeError("unknown dictionary " + quotedValue(name) + " (expected e.g. 4X4_50, ARUCO_ORIGINAL, "
                   "APRILTAG_36h11, or a dictionary file)");
}

Result<cv::Ptr<cv::aruco::Dictionary>> readDictionaryFile(const std::string& path) {
  YamlLimits opencv_limits;
  opencv_limits.merge_documents = true;  // as cv::FileStorage reads an appended file
  return readYamlFile<cv::Ptr<cv::aruco::Dictionary>>(path, [](YamlMap& top) { return readDictionary(top); },
                                                      opencv_limits);
}

Result<cv::Ptr<cv::aruco::Dictionary>> loadDictionary(const std::string& spec) {
  if (endsWith(spec, ".yml") || endsWith(spec, ".yaml") || std::filesystem::exists(spec))
    return readDictionaryFile(spec);
  return predefinedDictionary(spec);
}

int markerWidthWithBorderBits(const cv::aruco::Dictionary& dictionary) {
  return dictionary.markerSize + 2;
}

}  // namespace airground::perception
