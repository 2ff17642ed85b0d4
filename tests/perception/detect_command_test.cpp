// `airground detect` through its command function: JSON lines, and each bad input of the
// issue (corrupt PNG, empty file, missing file, unknown dictionary, malformed camera file)
// gives one error line naming it while the other images are still processed.

#include "detect_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>
#include <vector>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "airground/perception/marker_dictionary.h"
#include "synthetic_marker_image.h"
#include "temp_file.h"

namespace airground::perception {
namespace {

class DetectCommand : public ::testing::Test {
protected:
  void SetUp() override {
    const auto dictionary = predefinedDictionary("4X4_50");
    ASSERT_TRUE(dictionary);
    const test::DrawnMarkers drawn = test::drawMarkerGrid(**dictionary, {7, 9}, 64, 320, 240);
    cv::Mat mat(240, 320, CV_8UC1, const_cast<unsigned char*>(drawn.image.bitmap));
    good_ = test::tempPath("detect_good.png");
    cv::imwrite(good_, mat);
  }

  static std::vector<nlohmann::json> lines(const std::string& text) {
    std::vector<nlohmann::json> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
    return out;
  }

  static size_t lineCount(const std::string& text) {
    return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  }

  int run(const DetectOptions& options) {
    out_.str("");
    err_.str("");
    return runDetect(options, out_, err_);
  }

  std::string good_;
  std::ostringstream out_;
  std::ostringstream err_;
};

TEST_F(DetectCommand, PrintsOneJsonObjectPerImageWithIdsCornersAndTime) {
  DetectOptions options;
  options.images = {good_, good_};
  options.detector = "opencv";
  EXPECT_EQ(run(options), 0);
  const auto objects = lines(out_.str());
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0]["image"], good_);
  EXPECT_GE(objects[0]["ms"].get<double>(), 0.0);
  ASSERT_EQ(objects[0]["detections"].size(), 2u);
  const auto& d = objects[0]["detections"][0];
  EXPECT_TRUE(d["id"] == 7 || d["id"] == 9);
  EXPECT_EQ(d["corners"].size(), 4u);
  EXPECT_FALSE(d.contains("pose"));  // no camera given
  EXPECT_TRUE(err_.str().empty());
}

TEST_F(DetectCommand, GivesTheRobustDetectorsCornerConfidenceAndTheBitErrors) {
  DetectOptions options;
  options.images = {good_};
  options.detector = "robust";
  EXPECT_EQ(run(options), 0) << err_.str();
  const auto objects = lines(out_.str());
  ASSERT_EQ(objects.size(), 1u);
  ASSERT_FALSE(objects[0]["detections"].empty());
  for (const auto& d : objects[0]["detections"]) {
    EXPECT_EQ(d["bit_errors"], 0);  // clean markers
    ASSERT_EQ(d["corner_confidence"].size(), 4u);
    // A clean marker's edges are fitted up to every corner.
    for (const auto& c : d["corner_confidence"]) {
      EXPECT_GT(c.get<double>(), 0.5);
      EXPECT_LE(c.get<double>(), 1.0);
      // Written to 4 decimals, not a float's 17 digits.
      EXPECT_NEAR(c.get<double>() * 1e4, std::round(c.get<double>() * 1e4), 1e-6);
    }
  }
  // The baseline has no refiner: no confidence.
  options.detector = "opencv";
  EXPECT_EQ(run(options), 0);
  const auto baseline = lines(out_.str());  // kept: a range-for over a temporary's element dangles
  ASSERT_EQ(baseline.size(), 1u);
  for (const auto& d : baseline[0]["detections"]) EXPECT_FALSE(d.contains("corner_confidence"));
}

TEST_F(DetectCommand, GivesPosesWithCameraAndMarkerSize) {
  const std::string camera = test::tempPath("detect_camera.yml");
  {
    cv::FileStorage fs(camera, cv::FileStorage::WRITE);
    fs << "camera_matrix" << cv::Mat(cv::Matx33d(640, 0, 159.5, 0, 640, 119.5, 0, 0, 1));
  }
  DetectOptions options;
  options.images = {good_};
  options.detector = "opencv";
  options.camera_file = camera;
  options.marker_size_m = 0.1;
  EXPECT_EQ(run(options), 0) << err_.str();
  const auto objects = lines(out_.str());
  ASSERT_EQ(objects.size(), 1u);
  const auto& pose = objects[0]["detections"][0]["pose"];
  ASSERT_EQ(pose["t"].size(), 3u);
  ASSERT_EQ(pose["R"].size(), 9u);
  EXPECT_NEAR(pose["t"][2].get<double>(), 1.0, 0.03);
}

TEST_F(DetectCommand, CorruptPngIsNamedAndTheNextImageStillProcessed) {
  // A PNG signature followed by garbage.
  const std::string corrupt = test::writeTempFile("corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + "garbage");
  DetectOptions options;
  options.images = {corrupt, good_};
  options.detector = "opencv";
  EXPECT_NE(run(options), 0);
  EXPECT_EQ(lineCount(err_.str()), 1u);
  EXPECT_NE(err_.str().find(corrupt), std::string::npos);
  ASSERT_EQ(lines(out_.str()).size(), 1u);
  EXPECT_EQ(lines(out_.str())[0]["image"], good_);
}

TEST_F(DetectCommand, EmptyFileIsNamedAndTheNextImageStillProcessed) {
  const std::string empty = test::writeTempFile("empty.png", "");
  DetectOptions options;
  options.images = {empty, good_};
  options.detector = "opencv";
  EXPECT_NE(run(options), 0);
  EXPECT_EQ(lineCount(err_.str()), 1u);
  EXPECT_NE(err_.str().find(empty), std::string::npos);
  EXPECT_NE(err_.str().find("empty"), std::string::npos);
  EXPECT_EQ(lines(out_.str()).size(), 1u);
}

TEST_F(DetectCommand, MissingFileIsNamedAndTheOtherImagesStillProcessed) {
  const std::string missing = test::tempPath("does_not_exist.png");
  DetectOptions options;
  options.images = {good_, missing, good_};
  options.detector = "opencv";
  EXPECT_NE(run(options), 0);
  EXPECT_EQ(lineCount(err_.str()), 1u);
  EXPECT_NE(err_.str().find(missing), std::string::npos);
  EXPECT_EQ(lines(out_.str()).size(), 2u);
}

TEST_F(DetectCommand, UnknownDictionaryIsNamed) {
  DetectOptions options;
  options.images = {good_};
  options.detector = "opencv";
  options.dictionary = "4X4_77";
  EXPECT_NE(run(options), 0);
  EXPECT_EQ(lineCount(err_.str()), 1u);
  EXPECT_NE(err_.str().find("4X4_77"), std::string::npos);
  EXPECT_TRUE(out_.str().empty());
}

TEST_F(DetectCommand, MalformedCameraFileIsNamed) {
  const std::string camera = test::writeTempFile("bad_camera.xml", "<root><camera><px>abc</px></root");
  DetectOptions options;
  options.images = {good_};
  options.detector = "opencv";
  options.camera_file = camera;
  options.marker_size_m = 0.1;
  EXPECT_NE(run(options), 0);
  EXPECT_EQ(lineCount(err_.str()), 1u);
  EXPECT_NE(err_.str().find(camera), std::string::npos);
}

TEST_F(DetectCommand, AltitudeWithoutCameraIsAnErrorNamingTheOption) {
  DetectOptions options;
  options.images = {good_};
  options.detector = "opencv";
  options.altitude_m = 1.0;
  EXPECT_NE(run(options), 0);
  EXPECT_NE(err_.str().find("--altitude"), std::string::npos);
}

TEST_F(DetectCommand, ZeroOrNonFiniteSizesAreErrorsNamingTheOption) {
  for (const auto& [name, set] : std::vector<std::pair<std::string, void (*)(DetectOptions&)>>{
           {"--altitude", [](DetectOptions& o) { o.altitude_m = 0.0; }},
           {"--marker-px", [](DetectOptions& o) { o.marker_px = 0.0; }},
           {"--marker-px", [](DetectOptions& o) { o.marker_px = std::numeric_limits<double>::infinity(); }},
           {"--marker-size", [](DetectOptions& o) { o.marker_size_m = -0.1; }}}) {
    DetectOptions options;
    options.images = {good_};
    set(options);
    EXPECT_EQ(run(options), 2) << name;
    EXPECT_NE(err_.str().find(name), std::string::npos) << err_.str();
    EXPECT_EQ(lineCount(err_.str()), 1u) << err_.str();
    EXPECT_TRUE(out_.str().empty());
  }
}

TEST_F(DetectCommand, MarkerSideLongerThanTheImageIsNamedForEachImageWithoutAbort) {
  // a = 1e9 px once built a disk of 1.7e8 px and OpenCV threw (the program aborted).
  DetectOptions options;
  options.images = {good_, good_};
  options.marker_px = 1e9;
  EXPECT_EQ(run(options), 1);
  EXPECT_EQ(lineCount(err_.str()), 2u) << err_.str();
  EXPECT_NE(err_.str().find("--marker-px gives a marker side of"), std::string::npos) << err_.str();
  EXPECT_TRUE(out_.str().empty());
}

// --debug: the stages' pictures, timings.json and quads.json of each image.
TEST_F(DetectCommand, DebugWritesEachStageOfTheRobustDetector) {
  namespace fs = std::filesystem;
  const fs::path dir = test::tempPath("detect_debug_one");
  fs::remove_all(dir);
  DetectOptions options;
  options.images = {good_};
  ASSERT_EQ(run(options), 0);
  const std::vector<nlohmann::json> quiet = lines(out_.str());
  options.debug_dir = dir.string();
  ASSERT_EQ(run(options), 0) << err_.str();
  EXPECT_TRUE(err_.str().empty());
  const std::vector<nlohmann::json> recorded = lines(out_.str());
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(recorded[0]["detections"], quiet[0]["detections"]);  // the same detections
  for (const char* name : {"01_threshold.png", "02_components.png", "03_contour_candidates.png",
                           "04_masks.png", "05_quads.png", "06_decoded.png", "timings.json", "quads.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
  }
  std::ifstream in(dir / "timings.json");
  const nlohmann::json timings = nlohmann::json::parse(in);
  EXPECT_EQ(timings["detections"], 2);
  // No size given: the side range of the image, one octave per doubling, the later ones on
  // the image halved (files _x2, _x4, ...).
  ASSERT_GT(timings["octaves"].size(), 1u);
  EXPECT_EQ(timings["octaves"][0]["factor"], 1);
  EXPECT_EQ(timings["octaves"][1]["factor"], 2);
  EXPECT_TRUE(fs::is_regular_file(dir / "05_quads_x2.png"));
  for (const char* stage : {"threshold_ms", "components_ms", "isolate_ms", "masks_ms", "quads_ms", "decode_ms"}) {
    EXPECT_GE(timings["octaves"][0][stage].get<double>(), 0.0) << stage;
  }
  // A 320×240 input is drawn 3 times larger, so that its quads and labels can be read.
  EXPECT_EQ(timings["picture_zoom"], 3);
  const cv::Mat picture = cv::imread((dir / "06_decoded.png").string());
  EXPECT_EQ(picture.size(), cv::Size(960, 720));
}

TEST_F(DetectCommand, DebugWritesOneFolderPerImageWhenThereAreSeveral) {
  namespace fs = std::filesystem;
  const fs::path dir = test::tempPath("detect_debug_two");
  fs::remove_all(dir);
  DetectOptions options;
  options.images = {good_, good_};
  options.marker_px = 64;
  options.debug_dir = dir.string();
  ASSERT_EQ(run(options), 0) << err_.str();
  const std::string stem = fs::path(good_).stem().string();
  EXPECT_TRUE(fs::is_regular_file(dir / ("001_" + stem) / "06_decoded.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / ("002_" + stem) / "timings.json"));
  EXPECT_FALSE(fs::exists(dir / ("001_" + stem) / "01_threshold_x2.png"));  // one octave: the side is known
}

TEST_F(DetectCommand, DebugOnAFileOrAnUncreatableFolderIsAnErrorNamingTheOption) {
  const std::string file = test::writeTempFile("debug_is_a_file", "x");
  for (const std::string& dir : {file, file + "/sub"}) {
    DetectOptions options;
    options.images = {good_};
    options.debug_dir = dir;
    EXPECT_EQ(run(options), 2) << dir;
    EXPECT_EQ(lineCount(err_.str()), 1u) << err_.str();
    EXPECT_EQ(err_.str().rfind("airground detect: --debug: ", 0), 0u) << err_.str();
    EXPECT_NE(err_.str().find(dir), std::string::npos) << err_.str();
    EXPECT_TRUE(out_.str().empty());
  }
}

TEST_F(DetectCommand, DebugWithAnotherDetectorIsAnErrorNamingTheOption) {
  DetectOptions options;
  options.images = {good_};
  options.detector = "opencv";
  options.debug_dir = test::tempPath("detect_debug_opencv");
  EXPECT_EQ(run(options), 2);
  EXPECT_EQ(lineCount(err_.str()), 1u) << err_.str();
  EXPECT_NE(err_.str().find("--debug"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace airground::perception
