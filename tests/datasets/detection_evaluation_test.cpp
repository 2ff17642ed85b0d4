#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "process_temp_dir.h"
#include "airground/datasets/dataset_format.h"
#include "airground/datasets/detection_evaluation.h"
#include "airground/datasets/synthetic_frames.h"

namespace airground::datasets {
namespace {
namespace fs = std::filesystem;

class TempDataset {
public:
  explicit TempDataset(int n) {
    dir_ = airground::test::uniqueTempDir("eval");
    PresetParams p = presetParams(Preset::Clean);
    p.markers_min = 2;
    p.markers_max = 2;
    auto gen = SyntheticFrameGenerator::create(p, 3);
    DatasetInfo info;
    info.camera = DatasetCamera{gen->camera(), 320, 240};
    info.dictionary = "4X4_50";
    info.marker_side_m = 0.1;
    auto w = DatasetWriter::create(dir_.string(), info);
    for (int k = 0; k < n; ++k) {
      const RenderedFrame f = gen->frame(k).render();
      (void)w->add(f.image, f.truth);
    }
    (void)w->finish();
  }
  ~TempDataset() { fs::remove_all(dir_); }
  std::string path(const std::string& sub = "") const { return (dir_ / sub).string(); }

private:
  fs::path dir_;
};

TEST(DetectionEvaluation, FindsTheMarkersOfCleanFramesWithSmallErrors) {
  TempDataset t(4);
  auto d = readAirgroundDataset(t.path());
  ASSERT_TRUE(d.ok());
  EvaluationParams p;
  p.detectors = {"robust"};
  auto r = evaluateDetectors(*d, p);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DetectorOverall o = overall(*r, "robust");
  EXPECT_EQ(o.summary.markers, 8u);
  EXPECT_EQ(o.summary.detected, 8u);
  EXPECT_EQ(o.false_detections, 0u);
  EXPECT_DOUBLE_EQ(o.precision, 1.0);
  EXPECT_LT(o.summary.corner_rms_px.median, 0.5);
  EXPECT_LT(o.summary.translation_error_pct.median, 2.0);
  EXPECT_EQ(o.latency_ms.n, 4u);
  // Camera poses are known: one fused estimate per physical marker.
  EXPECT_EQ(o.fused_mean_error_mm.n, 8u);
}

TEST(DetectionEvaluation, UnreadableImageIsSkippedAndTheRestEvaluated) {
  TempDataset t(3);
  std::ofstream(t.path("images/000001.png")) << "not a png";
  auto d = readAirgroundDataset(t.path());
  ASSERT_TRUE(d.ok());
  EvaluationParams p;
  p.detectors = {"opencv"};
  auto r = evaluateDetectors(*d, p);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->skipped.size(), 1u);
  EXPECT_NE(r->skipped[0].find("000001.png: unreadable image"), std::string::npos) << r->skipped[0];
  EXPECT_EQ(overall(*r, "opencv").latency_ms.n, 2u);
}

TEST(DetectionEvaluation, UnknownDetectorIsAnError) {
  TempDataset t(1);
  auto d = readAirgroundDataset(t.path());
  EvaluationParams p;
  p.detectors = {"robust", "magic"};
  auto r = evaluateDetectors(*d, p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("unknown detector 'magic'"), std::string::npos);
}

TEST(DetectionEvaluation, AprilTagOnAnArucoDatasetIsNotedNotRun) {
  TempDataset t(1);
  auto d = readAirgroundDataset(t.path());
  EvaluationParams p;
  p.detectors = {"apriltag"};
  auto r = evaluateDetectors(*d, p);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->notes.size(), 1u);
  EXPECT_NE(r->notes[0].find("AprilTag families only"), std::string::npos);
  EXPECT_EQ(overall(*r, "apriltag").latency_ms.n, 0u);
  EXPECT_EQ(overall(*r, "apriltag").summary.markers, 0u);
}

TEST(DetectionEvaluation, DatasetWithoutCameraIsAnError) {
  Dataset d;
  d.root = "somewhere";
  auto r = evaluateDetectors(d, EvaluationParams{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no camera"), std::string::npos);
}

TEST(Statistic, MedianAndP95InterpolateOrderStatistics) {
  std::vector<double> v;
  for (int k = 1; k <= 21; ++k) v.push_back(k);
  const Statistic s = statistic(v);
  EXPECT_EQ(s.n, 21u);
  EXPECT_DOUBLE_EQ(s.mean, 11.0);
  EXPECT_DOUBLE_EQ(s.median, 11.0);
  EXPECT_DOUBLE_EQ(s.p95, 20.0);
}

}  // namespace
}  // namespace airground::datasets
