#pragma once
// ArUco dictionaries by name or from a file. The names are OpenCV's predefined ones, with or
// without the "DICT_" prefix ("4X4_50", "DICT_4X4_50", "ARUCO_ORIGINAL", "APRILTAG_36h11");
// a custom dictionary is a YAML file as cv::aruco::Dictionary::writeDictionary writes it:
//   nmarkers: 2
//   markersize: 4            # bits per side, border excluded
//   maxCorrectionBits: 1
//   marker_0: "1011010001011100"   # markersize² bits, row-major, 1 = white
//   marker_1: "..."

#include <string>
#include <vector>

#include <opencv2/aruco/dictionary.hpp>

#include "airground/core/result.h"

namespace airground::perception {

/// The predefined dictionary called `name` (case-insensitive, "DICT_" prefix optional).
Result<cv::Ptr<cv::aruco::Dictionary>> predefinedDictionary(const std::string& name);

/// A custom dictionary read from a YAML file; errors name the file and the field.
Result<cv::Ptr<cv::aruco::Dictionary>> readDictionaryFile(const std::string& path);

/// `spec` is a predefined name, or the path of a custom dictionary file (any spec that names
/// an existing file, or ends in .yml/.yaml).
Result<cv::Ptr<cv::aruco::Dictionary>> loadDictionary(const std::string& spec);

/// The canonical names of every predefined dictionary ("4X4_50", …), for help texts.
std::vector<std::string> predefinedDictionaryNames();

/// The marker's width in bits with its one-bit black border (b in the paper, section III.A.3).
int markerWidthWithBorderBits(const cv::aruco::Dictionary& dictionary);

}  // namespace airground::perception
