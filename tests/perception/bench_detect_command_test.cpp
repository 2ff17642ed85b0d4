// `airground bench detect` through its command function: the frames it times can be
// saved, a filter runs a subset, and a filter that matches nothing or a folder that
// cannot be written is a one-line error with a non-zero status.

#include "bench_detect_command.h"

#include <filesystem>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "process_temp_dir.h"

namespace airground::perception {
namespace {

BenchDetectOptions quickOptions() {
  BenchDetectOptions options;
  options.min_time_s = 0.01;
  return options;
}

TEST(BenchDetectCommand, SavesTheComposedFramesItTimes) {
  BenchDetectOptions options = quickOptions();
  options.filter = "opencv/320";
  options.save_frames = airground::test::processTempDir().string();
  std::ostringstream out, err;
  ASSERT_EQ(runBenchDetect(options, out, err), 0) << err.str();
  const cv::Mat small = cv::imread(options.save_frames + "/320x240.png", cv::IMREAD_UNCHANGED);
  const cv::Mat large = cv::imread(options.save_frames + "/640x480.png", cv::IMREAD_UNCHANGED);
  EXPECT_EQ(small.size(), cv::Size(320, 240));
  EXPECT_EQ(large.size(), cv::Size(640, 480));
  EXPECT_EQ(small.type(), CV_8UC1);
}

TEST(BenchDetectCommand, RunsOnlyTheBenchmarksTheFilterMatches) {
  BenchDetectOptions options = quickOptions();
  options.filter = "opencv/320";
  std::ostringstream out, err;
  ASSERT_EQ(runBenchDetect(options, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("detect/opencv/320x240"), std::string::npos);
  EXPECT_EQ(out.str().find("detect/robust-range"), std::string::npos);
  EXPECT_EQ(out.str().find("detect/opencv/640x480"), std::string::npos);
}

// The classic pipeline's threshold-and-contour stage alone is timed on the same frame and its
// ratio to opencv printed last in the frame's row: a number where both ran, "n/a" where they
// did not (the test reads no time: times are the benchmark's to report, not to assert).
TEST(BenchDetectCommand, TimesTheClassicContourStageAgainstOpenCv) {
  BenchDetectOptions options = quickOptions();
  options.filter = "(opencv|classic-contours)/320";
  std::ostringstream out, err;
  ASSERT_EQ(runBenchDetect(options, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("detect/classic-contours/320x240"), std::string::npos) << out.str();
  std::istringstream lines(out.str());
  std::string line;
  std::optional<double> classic_320;
  bool classic_640_missing = false;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string frame, last, field;
    fields >> frame;
    while (fields >> field) last = field;
    if (frame == "320x240" && !last.empty() && last != "n/a") classic_320 = std::stod(last);
    if (frame == "640x480" && last == "n/a") classic_640_missing = true;
  }
  ASSERT_TRUE(classic_320) << out.str();
  EXPECT_GT(*classic_320, 0.0);
  EXPECT_TRUE(classic_640_missing) << out.str();
}

TEST(BenchDetectCommand, FilterMatchingNothingIsAnErrorNamingIt) {
  BenchDetectOptions options = quickOptions();
  options.filter = "no-such-detector";
  std::ostringstream out, err;
  EXPECT_NE(runBenchDetect(options, out, err), 0);
  EXPECT_NE(err.str().find("--filter 'no-such-detector'"), std::string::npos) << err.str();
}

TEST(BenchDetectCommand, FilterThatIsNotARegularExpressionIsAnErrorSayingSo) {
  BenchDetectOptions options = quickOptions();
  options.filter = "([";
  std::ostringstream out, err;
  EXPECT_EQ(runBenchDetect(options, out, err), 2);
  EXPECT_NE(err.str().find("--filter '([' is not a regular expression"), std::string::npos) << err.str();
  EXPECT_TRUE(out.str().empty());  // nothing was timed
}

TEST(BenchDetectCommand, UnwritableFramesFolderIsAnErrorNamingTheFile) {
  BenchDetectOptions options = quickOptions();
  options.save_frames = (airground::test::processTempDir() / "missing" / "folder").string();
  std::ostringstream out, err;
  EXPECT_NE(runBenchDetect(options, out, err), 0);
  EXPECT_NE(err.str().find(options.save_frames + "/320x240.png"), std::string::npos) << err.str();
  EXPECT_EQ(err.str().find('\n'), err.str().size() - 1);  // one line
}

}  // namespace
}  // namespace airground::perception
