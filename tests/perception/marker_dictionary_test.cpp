#include "airground/perception/marker_dictionary.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "temp_file.h"

namespace airground::perception {
namespace {

using test::tempPath;
using test::writeTempFile;

TEST(MarkerDictionary, EveryPredefinedNameLoadsWithAndWithoutPrefix) {
  for (const std::string& name : predefinedDictionaryNames()) {
    const auto plain = predefinedDictionary(name);
    const auto prefixed = predefinedDictionary("DICT_" + name);
    ASSERT_TRUE(plain) << name;
    ASSERT_TRUE(prefixed) << name;
    EXPECT_EQ(cv::countNonZero((*plain)->bytesList.reshape(1) != (*prefixed)->bytesList.reshape(1)), 0) << name;
  }
  EXPECT_EQ(predefinedDictionaryNames().size(), 21u);
}

TEST(MarkerDictionary, NamesMatchOpenCvsDictionaries) {
  const auto d = predefinedDictionary("4X4_50");
  ASSERT_TRUE(d);
  EXPECT_EQ((*d)->markerSize, 4);
  EXPECT_EQ((*d)->bytesList.rows, 50);
  const auto april = predefinedDictionary("apriltag_36h11");
  ASSERT_TRUE(april);
  EXPECT_EQ((*april)->markerSize, 6);
  EXPECT_EQ((*april)->bytesList.rows, 587);
  const auto original = predefinedDictionary("ARUCO_ORIGINAL");
  ASSERT_TRUE(original);
  EXPECT_EQ((*original)->bytesList.rows, 1024);
  EXPECT_EQ(markerWidthWithBorderBits(**d), 6);
}

TEST(MarkerDictionary, UnknownNameIsAnErrorNamingIt) {
  const auto d = loadDictionary("4X4_51");
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("'4X4_51'"), std::string::npos);
  EXPECT_EQ(d.error().message.find('\n'), std::string::npos);
}

TEST(MarkerDictionary, CustomFileRoundTripsOpenCvsWriter) {
  const auto source = predefinedDictionary("5X5_50");
  ASSERT_TRUE(source);
  const std::string path = tempPath("dict_5x5.yml");
  {
    cv::Ptr<cv::FileStorage> fs = cv::makePtr<cv::FileStorage>(path, cv::FileStorage::WRITE);
    (*source)->writeDictionary(fs);
  }
  const auto read = loadDictionary(path);
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ((*read)->markerSize, 5);
  EXPECT_EQ((*read)->maxCorrectionBits, (*source)->maxCorrectionBits);
  EXPECT_EQ(cv::countNonZero((*read)->bytesList.reshape(1) != (*source)->bytesList.reshape(1)), 0);
}

TEST(MarkerDictionary, CustomFileWithShortCodeNamesTheField) {
  const std::string path = writeTempFile("dict_bad.yml",
                                     "%YAML:1.0\nnmarkers: 2\nmarkersize: 3\nmaxCorrectionBits: 0\n"
                                     "marker_0: \"101010101\"\nmarker_1: \"1010\"\n");
  const auto d = loadDictionary(path);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find(path), std::string::npos);
  EXPECT_NE(d.error().message.find("marker_1"), std::string::npos);
}

TEST(MarkerDictionary, CustomFileWithoutMarkerSizeNamesTheField) {
  const std::string path =
      writeTempFile("dict_nosize.yml", "%YAML:1.0\nnmarkers: 1\nmaxCorrectionBits: 0\n");
  const auto d = loadDictionary(path);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("markersize"), std::string::npos);
}

TEST(MarkerDictionary, MissingCustomFileIsAnErrorNamingIt) {
  const auto d = loadDictionary("/nonexistent/dictionary.yml");
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("/nonexistent/dictionary.yml"), std::string::npos);
}

TEST(MarkerDictionary, RefusesDeeplyNestedYamlBeforeParsing) {  // F02: SIGSEGV in cv::FileStorage
  const std::string path = writeTempFile("dict_deep.yml", "%YAML:1.0\n---\na: " + std::string(100000, '[') + "\n");
  const auto d = loadDictionary(path);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().message, path + ":3: lists and maps nested deeper than 64 levels");
}

TEST(MarkerDictionary, RefusesADuplicatedMarkerNamingBothLines) {  // F21
  const std::string path = writeTempFile("dict_dup.yml",
                                         "%YAML:1.0\nnmarkers: 1\nmarkersize: 2\nmaxCorrectionBits: 0\n"
                                         "marker_0: \"1010\"\nmarker_0: \"0101\"\n");
  const auto d = loadDictionary(path);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().message, path + ":6: field 'marker_0' is given twice (first on line 5)");
}

TEST(MarkerDictionary, RefusesAMarkerBeyondNmarkers) {
  const std::string path = writeTempFile("dict_extra.yml",
                                         "%YAML:1.0\nnmarkers: 1\nmarkersize: 2\nmaxCorrectionBits: 0\n"
                                         "marker_0: \"1010\"\nmarker_1: \"0101\"\n");
  const auto d = loadDictionary(path);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().message, path + ":6: field 'marker_1' is not a known field");
}

}  // namespace
}  // namespace airground::perception
