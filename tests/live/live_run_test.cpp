#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "airground/calib/extrinsics_file.h"
#include "airground/datasets/dataset_format.h"
#include "process_temp_dir.h"
#include "airground/perception/frames.h"
#include "line_receiver.h"
#include "live_run.h"
#include "live_test_doubles.h"

namespace airground::live {
namespace {
namespace fs = std::filesystem;

struct Outcome {
  int exit_code = 0;
  std::string out;
  std::string err;
};

Outcome run(LiveOptions options, std::unique_ptr<FrameSource> source = nullptr) {
  LiveParts parts;
  parts.source = std::move(source);
  parts.detector = std::make_unique<testing::PixelIdDetector>();
  options.pipeline.stats_period_s = 0.0;
  std::ostringstream out, err;
  std::atomic<bool> stop{false};
  Outcome o;
  o.exit_code = runLive(options, std::move(parts), out, err, stop);
  o.out = out.str();
  o.err = err.str();
  return o;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

fs::path freshDir(const std::string& name) { return airground::test::uniqueTempDir("live_run_" + name); }

TEST(LiveRun, WritesOneJsonLinePerProcessedFrame) {
  auto source = std::make_unique<testing::ScriptedFrameSource>();
  source->frames = 5;
  source->live = false;
  LiveOptions options;
  const Outcome o = run(options, std::move(source));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto out = lines(o.out);
  ASSERT_EQ(out.size(), 5u);  // a file source is not paced and never drops
  for (int i = 0; i < 5; ++i) {
    const auto j = nlohmann::json::parse(out[i]);
    EXPECT_EQ(j["frame"], i);
    EXPECT_DOUBLE_EQ(j["stamp_s"].get<double>(), i / 100.0);
    EXPECT_GE(j["latency_ms"].get<double>(), 0.0);
    ASSERT_EQ(j["detections"].size(), 1u);
    EXPECT_EQ(j["detections"][0]["id"], i);
    EXPECT_EQ(j["detections"][0]["corners"][1], nlohmann::json::array({5.0, 1.0}));
  }
  EXPECT_NE(o.err.find("summary: "), std::string::npos);
}

TEST(LiveRun, GroundStationReceivesEveryJsonLineOverTcp) {
  testing::LineReceiver station(true);
  auto source = std::make_unique<testing::ScriptedFrameSource>();
  source->frames = 200;
  source->live = false;
  LiveOptions options;
  options.publish = "tcp://127.0.0.1:" + std::to_string(station.port());
  const Outcome o = run(options, std::move(source));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto out = lines(o.out);
  ASSERT_EQ(station.waitFor(out.size()), out.size());
  EXPECT_EQ(station.lines(), out);
  EXPECT_NE(o.err.find("published " + std::to_string(out.size()) + " lines"), std::string::npos);
}

TEST(LiveRun, PlacesMarkersInTheInertialFrameWithPosesAndExtrinsics) {
  const fs::path dir = freshDir("poses");
  std::ofstream(dir / "poses.csv") << "0,1,2,3,1,0,0,0\n1,1,2,3,1,0,0,0\n";
  calib::CameraExtrinsics extrinsics;
  extrinsics.bTc = perception::downwardCameraInBody();
  ASSERT_TRUE(calib::writeExtrinsicsFile((dir / "extrinsics.yaml").string(), extrinsics));
  auto source = std::make_unique<testing::ScriptedFrameSource>();
  source->frames = 3;
  source->live = false;
  LiveOptions options;
  options.pose_source = (dir / "poses.csv").string();
  options.extrinsics_file = (dir / "extrinsics.yaml").string();
  LiveParts parts;
  parts.source = std::move(source);
  auto detector = std::make_unique<testing::PixelIdDetector>();
  detector->pose_z_m = 2.0;  // 2 m along the optical axis, which points down
  parts.detector = std::move(detector);
  options.pipeline.stats_period_s = 0.0;
  std::ostringstream out, err;
  std::atomic<bool> stop{false};
  ASSERT_EQ(runLive(options, std::move(parts), out, err, stop), 0) << err.str();
  const auto j = nlohmann::json::parse(lines(out.str()).back());
  const auto& t = j["detections"][0]["iTm"]["t"];
  EXPECT_NEAR(t[0].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(t[1].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(t[2].get<double>(), 1.0, 1e-9);  // 3 m up, 2 m down
  EXPECT_EQ(j["detections"][0]["fused"]["observations"], 1u);  // id differs per frame
  // the summary says how each frame's pose was found, and where the stamps came from
  EXPECT_NE(err.str().find("live: poses from '" + options.pose_source +
                           "': 3 found (0 after waiting), 0 into the future, 0 into the past, 0 before the first pose"),
            std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("live: frame stamps: media time"), std::string::npos);
}

TEST(LiveRun, RecordKeepsFramesAndJsonLines) {
  const fs::path dir = freshDir("record");
  auto source = std::make_unique<testing::ScriptedFrameSource>();
  source->frames = 4;
  source->live = false;
  LiveOptions options;
  options.record_dir = (dir / "rec").string();
  options.marker_size_m = 0.1;  // a recording records it (dataset eval needs it)
  const Outcome o = run(options, std::move(source));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::ifstream jsonl(dir / "rec" / "detections.jsonl");
  std::stringstream recorded;
  recorded << jsonl.rdbuf();
  EXPECT_EQ(recorded.str(), o.out);
  const cv::Mat last = cv::imread((dir / "rec" / "images" / "000003.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(last.empty());
  EXPECT_EQ(last.at<unsigned char>(0, 0), 3);
}

TEST(LiveRun, RecordingIsADatasetThatDatasetEvalReads) {
  const fs::path dir = freshDir("record_dataset");
  auto source = std::make_unique<testing::ScriptedFrameSource>();
  source->frames = 4;
  source->live = false;
  LiveOptions options;
  options.record_dir = (dir / "rec").string();
  options.dictionary = "5X5_100";
  options.marker_size_m = 0.15;
  ASSERT_EQ(run(options, std::move(source)).exit_code, 0);
  auto d = datasets::readAirgroundDataset((dir / "rec").string());
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_FALSE(d->info.has_ground_truth);
  EXPECT_EQ(d->info.dictionary, "5X5_100");
  EXPECT_DOUBLE_EQ(d->info.marker_side_m, 0.15);
  ASSERT_EQ(d->frames.size(), 4u);
  EXPECT_EQ(fs::path(d->frames[3].image).filename(), "000003.png");
  EXPECT_FALSE(d->frames[0].truth.has_value());
}

TEST(LiveRun, RecordRefusesAFolderThatHoldsADataset) {
  const fs::path dir = freshDir("record_taken");
  std::ofstream(dir / "dataset.yaml") << "format: airground-dataset\n";
  LiveOptions options;
  options.source = (dir / "img_%04d.png").string();
  options.record_dir = dir.string();
  options.marker_size_m = 0.1;
  const Outcome o = run(options, std::make_unique<testing::ScriptedFrameSource>());
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("argument --record: '" + dir.string() + "' already holds a recording or a dataset"),
            std::string::npos) << o.err;
}

TEST(LiveRun, DeviceThatDoesNotExistIsAClearErrorAndNonZeroExit) {
  LiveOptions options;
  options.source = "/dev/video93";
  const Outcome o = run(options);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_EQ(o.err, "airground live: source '/dev/video93': no such device\n");
}

TEST(LiveRun, FileThatIsNotAVideoIsAClearErrorAndNonZeroExit) {
  const fs::path dir = freshDir("notvideo");
  const std::string path = (dir / "flight.mp4").string();
  std::ofstream(path) << "not a video\n";
  LiveOptions options;
  options.source = path;
  const Outcome o = run(options);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_EQ(o.err, "airground live: source '" + path + "': not a video file FFmpeg can decode\n");
}

TEST(LiveRun, CameraFileThatDoesNotMatchTheFrameSizeIsAClearErrorAndNonZeroExit) {
  const fs::path dir = freshDir("camera");
  std::ofstream(dir / "camera.xml") << R"(<?xml version="1.0"?>
<root>
  <camera>
    <name>cam</name>
    <image_width>800</image_width>
    <image_height>600</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>600</px><py>600</py><u0>400</u0><v0>300</v0>
    </model>
  </camera>
</root>
)";
  for (int i = 0; i < 3; ++i)
    cv::imwrite((dir / ("f" + std::to_string(i) + ".png")).string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)));
  LiveOptions options;
  options.source = dir.string();
  options.camera_file = (dir / "camera.xml").string();
  const Outcome o = run(options);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("airground live: camera file '" + options.camera_file +
                       "' is calibrated for 800x600 but source '" + dir.string() + "' delivers 640x480"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;  // no summary of a run that did nothing
  EXPECT_TRUE(o.out.empty());
}

// The detector live makes itself (none given): a dictionary it cannot load is the --dict
// option's error, a name outside the detectors the --detector option's.
TEST(LiveRun, UnknownDictionaryNamesTheDictOptionAndUnknownDetectorTheDetectorOption) {
  const fs::path dir = freshDir("unknown_dictionary");
  cv::imwrite((dir / "f0.png").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(0)));
  auto runMakingTheDetector = [&](const std::string& detector, const std::string& dictionary) {
    LiveOptions options;
    options.source = dir.string();
    options.detector = detector;
    options.dictionary = dictionary;
    options.pipeline.stats_period_s = 0.0;
    std::ostringstream out, err;
    std::atomic<bool> stop{false};
    const int status = runLive(options, LiveParts{}, out, err, stop);
    EXPECT_NE(status, 0) << detector << " " << dictionary;
    EXPECT_TRUE(out.str().empty());
    return err.str();
  };
  const std::string dict = runMakingTheDetector("robust", "FOO_1");
  EXPECT_EQ(dict.rfind("airground live: argument --dict: unknown dictionary 'FOO_1'", 0), 0u) << dict;
  const std::string family = runMakingTheDetector("apriltag", "99h99");
  EXPECT_EQ(family.rfind("airground live: argument --dict: ", 0), 0u) << family;
  const std::string name = runMakingTheDetector("yolo", "4X4_50");
  EXPECT_EQ(name.rfind("airground live: argument --detector: unknown detector 'yolo'", 0), 0u) << name;
}

// Options live would otherwise ignore or misread: one line naming each, before any frame.
TEST(LiveRun, AltitudeWithoutItsCameraAndNegativeLimitsAreRefusedNamingTheOption) {
  const fs::path dir = freshDir("refused_options");
  cv::imwrite((dir / "f0.png").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(0)));
  const std::vector<std::pair<std::function<void(LiveOptions&)>, std::string>> cases = {
      {[](LiveOptions& o) { o.altitude_m = 2.0; }, "argument --altitude: needs --camera and --marker-size"},
      {[](LiveOptions& o) { o.altitude_m = 2.0, o.marker_size_m = 0.2; }, "argument --altitude: needs --camera"},
      {[](LiveOptions& o) { o.pipeline.max_duration_s = -5.0; }, "argument --duration: "},
      {[](LiveOptions& o) { o.pipeline.max_duration_s = std::nan(""); }, "argument --duration: "},
      {[](LiveOptions& o) { o.pipeline.max_frames = -1; }, "argument --max-frames: "}};
  for (const auto& [set, expected] : cases) {
    LiveOptions options;
    options.source = dir.string();
    set(options);
    const Outcome o = run(options);
    EXPECT_EQ(o.exit_code, 1) << expected;
    EXPECT_EQ(o.err.rfind("airground live: " + expected, 0), 0u) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_TRUE(o.out.empty()) << expected;
  }
  // --stats-period: run() sets it to 0 itself, so through runLive directly.
  LiveOptions options;
  options.source = dir.string();
  options.pipeline.stats_period_s = -1.0;
  std::ostringstream out, err;
  std::atomic<bool> stop{false};
  LiveParts parts;
  parts.detector = std::make_unique<testing::PixelIdDetector>();
  EXPECT_EQ(runLive(options, std::move(parts), out, err, stop), 1);
  EXPECT_EQ(err.str().rfind("airground live: argument --stats-period: ", 0), 0u) << err.str();
}

TEST(LiveRun, PoseSourceWithoutExtrinsicsIsAnError) {
  LiveOptions options;
  options.source = "/dev/video93";
  options.pose_source = "udp://127.0.0.1:0";
  const Outcome o = run(options);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("--pose-source: needs --extrinsics"), std::string::npos);
}

TEST(LiveRun, BadPublishUrlIsAnError) {
  LiveOptions options;
  options.source = "/dev/video93";
  options.publish = "http://station:80";
  const Outcome o = run(options);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_EQ(o.err, "airground live: argument --publish: 'http://station:80' must start with tcp:// or udp://\n");
}

}  // namespace
}  // namespace airground::live
