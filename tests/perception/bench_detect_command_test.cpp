// `airground bench detect` through its command function: the frames it times can be
// saved, a filter runs a subset, and a filter that matches nothing or a folder that
// cannot be written is a one-line error with a non-zero status.

#include "bench_detect_command.h"

#include <cmath>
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
  EXPECT_EQ(err.str().find('\n'), err.str().size() - 1) << err.str();  // one line, not Google Benchmark's too
  EXPECT_TRUE(out.str().empty()) << out.str();                         // no table of n/a
}

TEST(BenchDetectCommand, FilterThatIsNotARegularExpressionIsAnErrorSayingSo) {
  BenchDetectOptions options = quickOptions();
  options.filter = "([";
  std::ostringstream out, err;
  EXPECT_EQ(runBenchDetect(options, out, err), 2);
  EXPECT_NE(err.str().find("--filter '([' is not a regular expression"), std::string::npos) << err.str();
  EXPECT_TRUE(out.str().empty());  // nothing was timed
}

// With repetitions, each benchmark runs that many times (interleaved with the others) and the
// ratio table takes the median's CPU time: the table's opencv time is the one of Google
// Benchmark's "_median" row, to the row's three printed digits.
TEST(BenchDetectCommand, RepeatedRunsGiveTheTableTheirMedian) {
  BenchDetectOptions options = quickOptions();
  options.filter = "opencv/320";
  options.repetitions = 3;
  std::ostringstream out, err;
  ASSERT_EQ(runBenchDetect(options, out, err), 0) << err.str();
  std::istringstream lines(out.str());
  std::string line;
  int repetition_rows = 0;
  std::optional<double> median_row, table;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string name;
    fields >> name;
    if (name.rfind("detect/opencv/320x240/", 0) == 0) {
      double real_ms = 0.0, cpu_ms = 0.0;
      std::string unit;
      fields >> real_ms >> unit >> cpu_ms;
      if (name.size() > 7 && name.compare(name.size() - 7, 7, "_median") == 0) median_row = cpu_ms;
      else if (name.find('_', name.rfind('/')) == std::string::npos) ++repetition_rows;
    }
    if (name == "320x240") {
      double opencv_ms = 0.0;
      if (fields >> opencv_ms) table = opencv_ms;
    }
  }
  EXPECT_EQ(repetition_rows, 3) << out.str();
  EXPECT_NE(out.str().find("median of 3 runs"), std::string::npos) << out.str();
  ASSERT_TRUE(median_row && table) << out.str();
  EXPECT_NEAR(*table, *median_row, 0.005 * *median_row + 0.0051) << out.str();
}

TEST(BenchDetectCommand, RepetitionsOutsideTheirRangeAreAnErrorNamingTheArgument) {
  for (const int repetitions : {0, -2, kMaxBenchRepetitions + 1}) {
    BenchDetectOptions options = quickOptions();
    options.repetitions = repetitions;
    std::ostringstream out, err;
    EXPECT_EQ(runBenchDetect(options, out, err), 2) << repetitions;
    EXPECT_NE(err.str().find("--repetitions " + std::to_string(repetitions)), std::string::npos) << err.str();
    EXPECT_EQ(err.str().find('\n'), err.str().size() - 1);  // one line
    EXPECT_TRUE(out.str().empty());  // nothing was timed
  }
}

// Google Benchmark aborts on a minimum time that is not positive: refused before it runs.
TEST(BenchDetectCommand, MinimumTimeThatIsNotPositiveIsAnErrorNamingTheArgument) {
  for (const double seconds : {0.0, -1.0, std::nan("")}) {
    BenchDetectOptions options = quickOptions();
    options.min_time_s = seconds;
    std::ostringstream out, err;
    EXPECT_EQ(runBenchDetect(options, out, err), 2) << seconds;
    EXPECT_NE(err.str().find("--min-time "), std::string::npos) << err.str();
    EXPECT_EQ(err.str().find('\n'), err.str().size() - 1);  // one line
    EXPECT_TRUE(out.str().empty());
  }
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
