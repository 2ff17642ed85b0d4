#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "process_temp_dir.h"
#include "airground/datasets/dataset_format.h"
#include "airground/datasets/dataset_loader.h"
#include "airground/datasets/detection_evaluation.h"
#include "airground/render/synthetic_frames.h"

namespace airground::datasets {
namespace {
namespace fs = std::filesystem;

class TempDataset {
public:
  explicit TempDataset(int n) {
    dir_ = airground::test::uniqueTempDir("eval");
    render::PresetParams p = render::presetParams(render::Preset::Clean);
    p.markers_min = 2;
    p.markers_max = 2;
    auto gen = render::SyntheticFrameGenerator::create(p, 3);
    DatasetInfo info;
    info.camera = DatasetCamera{gen->camera(), 320, 240};
    info.dictionary = "4X4_50";
    info.marker_side_m = 0.1;
    auto w = DatasetWriter::create(dir_.string(), info);
    for (int k = 0; k < n; ++k) {
      const render::RenderedFrame f = gen->frame(k).render();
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

TEST(OutwardCornerOffset, IsMinusTheShrinkOfACornerSetAndZeroForAShift) {
  // A turned, slightly perspective quad (u, v), and the same quad shrunk 0.5 px towards its
  // centroid along each corner's direction, and shifted by (0.7, -0.3).
  const std::array<vpImagePoint, 4> truth = {vpImagePoint(20.0, 10.0), vpImagePoint(12.0, 41.0),
                                             vpImagePoint(43.0, 50.0), vpImagePoint(51.0, 18.0)};
  double cu = 0.0, cv = 0.0;
  for (const auto& p : truth) cu += p.get_u() / 4.0, cv += p.get_v() / 4.0;
  std::array<vpImagePoint, 4> shrunk = truth, shifted = truth;
  for (int k = 0; k < 4; ++k) {
    const double du = truth[k].get_u() - cu, dv = truth[k].get_v() - cv, n = std::hypot(du, dv);
    shrunk[k].set_uv(truth[k].get_u() - 0.5 * du / n, truth[k].get_v() - 0.5 * dv / n);
    shifted[k].set_uv(truth[k].get_u() + 0.7, truth[k].get_v() - 0.3);
  }
  EXPECT_NEAR(outwardCornerOffsetPx(shrunk, truth), -0.5, 1e-12);
  EXPECT_NEAR(outwardCornerOffsetPx(truth, truth), 0.0, 1e-12);
  // A shift moves two corners outward and two inward; for this quad the mean is small but
  // not zero (the unit vectors to its corners do not sum to zero).
  EXPECT_LT(std::abs(outwardCornerOffsetPx(shifted, truth)), 0.2);
}

TEST(DetectionEvaluation, OpenCvCornersSitInsideTheEdgeAndTheRobustOnesOnIt) {
  TempDataset t(4);
  auto d = readAirgroundDataset(t.path());
  ASSERT_TRUE(d.ok());
  EvaluationParams p;
  p.detectors = {"robust", "opencv"};
  auto r = evaluateDetectors(*d, p);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DetectorSummary robust = overall(*r, "robust").summary, opencv = overall(*r, "opencv").summary;
  ASSERT_GT(opencv.corner_offset_px.n, 0u);
  // Corners from contour pixel centres sit about half a pixel inside the true edge
  // (the perception issue); corners from fitted edge lines do not.
  EXPECT_LT(opencv.corner_offset_px.median, -0.3);
  EXPECT_LT(std::abs(robust.corner_offset_px.median), 0.1);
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
  EXPECT_NE(r->skipped[0].find("000001.png: not a readable image"), std::string::npos) << r->skipped[0];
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

TEST(DetectionEvaluation, FolderOfImagesGivesDetectionsAndLatencyOnly) {
  TempDataset t(3);
  auto truth = readAirgroundDataset(t.path());
  ASSERT_TRUE(truth.ok());
  auto folder = readImageFolder(t.path("images"));
  ASSERT_TRUE(folder.ok()) << folder.error().message;
  EvaluationParams p;
  p.detectors = {"robust", "opencv"};
  p.dictionary = "4X4_50";
  auto r = evaluateDetectors(*folder, p);
  ASSERT_TRUE(r.ok()) << r.error().message;
  for (const std::string& name : p.detectors) {
    const DetectorOverall o = overall(*r, name);
    EXPECT_EQ(o.frames, 3u) << name;
    EXPECT_EQ(o.summary.markers, 0u) << name;  // nothing to compare with
    EXPECT_EQ(o.detections, 0u) << name;       // none counted as right or false
    EXPECT_EQ(o.latency_ms.n, 3u) << name;
  }
  // The robust detector (a range of sides: no altitude) reads the ids the truth has.
  std::size_t f = 0;
  for (const FrameRecord& fr : r->frames) {
    if (fr.detector != "robust") continue;
    std::vector<int> expected;
    for (const MarkerTruth& m : truth->frames[f].truth->markers) expected.push_back(m.id);
    std::vector<int> got = fr.ids;
    std::sort(expected.begin(), expected.end());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << "frame " << f;
    EXPECT_FALSE(fr.has_truth);
    ++f;
  }
  EXPECT_EQ(f, 3u);
}

TEST(DetectionEvaluation, FolderOfImagesWithoutDictionaryIsAnError) {
  TempDataset t(1);
  auto folder = readImageFolder(t.path("images"));
  ASSERT_TRUE(folder.ok());
  EvaluationParams p;
  p.detectors = {"opencv"};
  auto r = evaluateDetectors(*folder, p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("--dict"), std::string::npos) << r.error().message;
  p.dictionary = "5X5_7000";
  r = evaluateDetectors(*folder, p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("unknown dictionary '5X5_7000'"), std::string::npos) << r.error().message;
}

MarkerRecord record(bool fully_visible, bool detected, bool wrong_id = false) {
  MarkerRecord r;
  r.detector = "robust";
  r.fully_visible = fully_visible;
  r.detected = detected;
  r.wrong_id = wrong_id;
  return r;
}

TEST(DetectionEvaluation, OverallRecallCountsFullyVisibleMarkersAndPartialOnesApart) {
  EvaluationResult r;
  r.detectors = {"robust"};
  r.markers = {record(true, true), record(true, true), record(true, false), record(false, false),
               record(false, false, /*wrong_id=*/true)};
  FrameRecord f;
  f.detector = "robust";
  f.has_truth = true;
  f.detections = 3;
  r.frames = {f};
  const DetectorOverall o = overall(r, "robust");
  EXPECT_EQ(o.summary.markers, 3u);
  EXPECT_DOUBLE_EQ(o.summary.recall, 2.0 / 3.0);
  EXPECT_EQ(o.partial.markers, 2u);
  EXPECT_EQ(o.partial.detected, 0u);
  // A wrong id on a partial marker still costs precision.
  EXPECT_DOUBLE_EQ(o.precision, 1.0 - 1.0 / 3.0);
}

TEST(DetectionEvaluation, AltitudeErrorFactorIsSeededPerFrameAndWithinThePercentage) {
  EvaluationParams p;
  p.altitude_error_pct = 60.0;
  p.altitude_error_seed = 4;
  bool varies = false;
  for (std::size_t f = 0; f < 50; ++f) {
    const double k = altitudeErrorFactor(p, f);
    EXPECT_GE(k, 0.4);
    EXPECT_LE(k, 1.6);
    EXPECT_EQ(k, altitudeErrorFactor(p, f));  // the same for the same (seed, frame)
    varies = varies || k != altitudeErrorFactor(p, 0);
  }
  EXPECT_TRUE(varies);
  EvaluationParams other = p;
  other.altitude_error_seed = 5;
  EXPECT_NE(altitudeErrorFactor(p, 0), altitudeErrorFactor(other, 0));
  p.altitude_error_pct = 0.0;
  EXPECT_EQ(altitudeErrorFactor(p, 3), 1.0);
}

/// The robust detector on 6 clean frames, given the altitude with that error.
EvaluationResult robustWithAltitudeError(double error_pct, std::uint64_t seed = 1) {
  TempDataset t(6);
  auto d = readAirgroundDataset(t.path());
  EXPECT_TRUE(d.ok());
  EvaluationParams p;
  p.detectors = {"robust"};
  p.altitude_error_pct = error_pct;
  p.altitude_error_seed = seed;
  auto r = evaluateDetectors(*d, p);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? *r : EvaluationResult{};
}

TEST(DetectionEvaluation, ZeroAltitudeErrorGivesTheDefaultResult) {
  const EvaluationResult exact = robustWithAltitudeError(0.0), zero = robustWithAltitudeError(0.0, 99);
  ASSERT_EQ(exact.markers.size(), zero.markers.size());
  ASSERT_FALSE(exact.markers.empty());
  for (std::size_t k = 0; k < exact.markers.size(); ++k) {
    EXPECT_EQ(exact.markers[k].detected, zero.markers[k].detected);
    EXPECT_EQ(exact.markers[k].corner_rms_px, zero.markers[k].corner_rms_px);
  }
}

TEST(DetectionEvaluation, LargeAltitudeErrorLowersTheRobustDetectorsRecall) {
  EXPECT_LT(overall(robustWithAltitudeError(60.0), "robust").summary.recall,
            overall(robustWithAltitudeError(0.0), "robust").summary.recall);
}

TEST(DetectionEvaluation, AltitudeErrorOutsideAPercentageIsAnError) {
  TempDataset t(1);
  auto d = readAirgroundDataset(t.path());
  ASSERT_TRUE(d.ok());
  const std::pair<double, const char*> bad[] = {{-1.0, "-1"}, {100.0, "100"}, {std::nan(""), "nan"}};
  for (const auto& [value, text] : bad) {
    EvaluationParams p;
    p.altitude_error_pct = value;
    auto r = evaluateDetectors(*d, p);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.error().message.find(std::string("--altitude-error: ") + text + " is not a percentage"), std::string::npos)
        << r.error().message;
  }
}

TEST(DetectionEvaluation, AltitudeErrorWithAnUnknownAltitudeIsAnError) {
  TempDataset t(1);
  auto d = readAirgroundDataset(t.path());
  ASSERT_TRUE(d.ok());
  EvaluationParams p;
  p.known_altitude = false;
  p.altitude_error_pct = 10.0;
  auto r = evaluateDetectors(*d, p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("--unknown-altitude"), std::string::npos) << r.error().message;
}

TEST(DatasetFormat, RecordingWithoutGroundTruthReadsItsImagesInNameOrder) {
  TempDataset t(3);
  const fs::path dir = airground::test::uniqueTempDir("recording");
  fs::create_directories(dir / kImagesFolder);
  for (const char* name : {"000007.png", "000002.png", "000005.png"})
    fs::copy_file(t.path("images/000000.png"), dir / kImagesFolder / name);
  DatasetInfo info;
  info.dictionary = "4X4_50";
  info.marker_side_m = 0.1;
  info.has_ground_truth = false;
  info.made_by = {{"tool", "airground live"}};
  ASSERT_TRUE(writeDatasetYaml((dir / kDatasetYaml).string(), info, 3).ok());
  auto d = readAirgroundDataset(dir.string());
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_FALSE(d->info.has_ground_truth);
  EXPECT_FALSE(d->info.camera.has_value());
  ASSERT_EQ(d->frames.size(), 3u);
  EXPECT_EQ(fs::path(d->frames[0].image).filename(), "000002.png");
  EXPECT_EQ(fs::path(d->frames[2].image).filename(), "000007.png");
  for (const DatasetFrame& f : d->frames) EXPECT_FALSE(f.truth.has_value());
  fs::remove_all(dir);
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
