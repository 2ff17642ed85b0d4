// The accuracy suite: small fixed-seed datasets rendered by the paper and stress presets,
// and ViSP's real AprilTag benchmark images, evaluated with `dataset eval`'s code. The
// thresholds are the acceptance figures of the perception issue (paper preset), the
// baseline comparison (stress preset: the robust detector must not lose to OpenCV's) and
// ViSP's own test tolerances (benchmark), so a change that makes a detector worse fails.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "process_temp_dir.h"
#include "visp_images.h"
#include "airground/datasets/dataset_format.h"
#include "airground/datasets/dataset_loader.h"
#include "airground/datasets/detection_evaluation.h"
#include "airground/render/synthetic_frames.h"

namespace airground::datasets {
namespace {
namespace fs = std::filesystem;

/// Renders n frames of a preset into a temporary dataset, evaluates the detectors on it once
/// for the whole suite, and removes the folder.
class PresetEvaluation {
public:
  PresetEvaluation(render::Preset preset, std::uint64_t seed, int n, std::vector<std::string> detectors,
                   bool known_altitude = true, unsigned width = 0, unsigned height = 0) {
    dir_ = airground::test::uniqueTempDir("accuracy");
    render::PresetParams params = render::presetParams(preset);
    if (width > 0) {
      // The same optics at another resolution: the focal length scales with the width.
      params.focal_px *= static_cast<double>(width) / params.width;
      params.width = width;
      params.height = height;
    }
    auto gen = render::SyntheticFrameGenerator::create(params, seed);
    DatasetInfo info;
    info.camera = DatasetCamera{gen->camera(), gen->params().width, gen->params().height};
    info.dictionary = gen->params().dictionary;
    info.marker_side_m = gen->params().marker_side_m;
    auto w = DatasetWriter::create(dir_.string(), info);
    for (int k = 0; k < n; ++k) {
      const render::RenderedFrame f = gen->frame(k).render();
      (void)w->add(f.image, f.truth);
    }
    (void)w->finish();
    auto d = readAirgroundDataset(dir_.string());
    EvaluationParams p;
    p.detectors = std::move(detectors);
    p.known_altitude = known_altitude;
    result_ = *evaluateDetectors(*d, p);
  }
  ~PresetEvaluation() { fs::remove_all(dir_); }
  const EvaluationResult& result() const { return result_; }

private:
  fs::path dir_;
  EvaluationResult result_;
};

const EvaluationResult& paper() {
  static const PresetEvaluation e(render::Preset::Paper, 2026, 60, {"robust", "opencv"});
  return e.result();
}
const EvaluationResult& stress() {
  static const PresetEvaluation e(render::Preset::Stress, 2027, 40, {"robust", "opencv"});
  return e.result();
}

// Any view (issue 12): tilts 0-70 degrees, 0.3-5 m, with the marker side unknown to the
// robust detector, at 640×480 and 1920×1080.
const EvaluationResult& oblique() {
  static const PresetEvaluation e(render::Preset::Oblique, 2028, 60, {"robust", "opencv"}, false);
  return e.result();
}
const EvaluationResult& obliqueHd() {
  static const PresetEvaluation e(render::Preset::Oblique, 2029, 8, {"robust", "opencv"}, false, 1920, 1080);
  return e.result();
}
// The harder strokes (issue 12), with the altitude known and unknown.
const EvaluationResult& strokesKnown() {
  static const PresetEvaluation e(render::Preset::Strokes, 2030, 80, {"robust"}, true);
  return e.result();
}
const EvaluationResult& strokesUnknown() {
  static const PresetEvaluation e(render::Preset::Strokes, 2030, 80, {"robust"}, false);
  return e.result();
}

bool withStrokes(const MarkerRecord& r) { return inPerturbationGroup(r, "strokes"); }
bool clean(const MarkerRecord& r) { return r.perturbations.empty(); }

TEST(AccuracyPaper, SuiteHasMarkersOfBothKinds) {
  EXPECT_GE(select(paper(), "robust", withStrokes).size(), 40u);
  EXPECT_GE(select(paper(), "robust", clean).size(), 40u);
}

// The perception issue's figure (≥ 98%).
TEST(AccuracyPaper, RobustFindsMarkersWithStrokes) {
  EXPECT_GE(summarize(select(paper(), "robust", withStrokes)).recall, 0.98);
}

TEST(AccuracyPaper, RobustFindsCleanMarkers) {
  EXPECT_GE(summarize(select(paper(), "robust", clean)).recall, 0.99);
}

TEST(AccuracyPaper, RobustReadsNoWrongId) {
  EXPECT_EQ(summarize(select(paper(), "robust")).wrong_ids, 0u);
  for (const FalseDetection& f : paper().false_detections) EXPECT_NE(f.detector, "robust") << "frame " << f.frame;
}

TEST(AccuracyPaper, RobustCornersWithinAQuarterPixelRms) {
  // RMS over all detected markers' corners (the perception issue's corner figure).
  double sum = 0.0;
  std::size_t n = 0;
  for (const MarkerRecord* r : select(paper(), "robust"))
    if (r->detected) {
      sum += r->corner_rms_px * r->corner_rms_px;
      ++n;
    }
  ASSERT_GT(n, 0u);
  EXPECT_LE(std::sqrt(sum / n), 0.25);
}

TEST(AccuracyPaper, RobustPoseWithinOnePercentOfDistance) {
  EXPECT_LE(summarize(select(paper(), "robust")).translation_error_pct.median, 1.0);
}

TEST(AccuracyPaper, OpenCvBaselineFindsCleanMarkersAndReadsNoWrongId) {
  const DetectorSummary s = summarize(select(paper(), "opencv", clean));
  EXPECT_GE(s.recall, 0.9);
  EXPECT_EQ(summarize(select(paper(), "opencv")).wrong_ids, 0u);
}

TEST(AccuracyStress, RobustRecallNotBelowOpenCvOnFullyVisibleMarkers) {
  auto visible = [](const MarkerRecord& r) { return r.fully_visible; };
  const double robust = summarize(select(stress(), "robust", visible)).recall;
  const double opencv = summarize(select(stress(), "opencv", visible)).recall;
  EXPECT_GE(robust, opencv);
}

TEST(AccuracyStress, RobustCornersCloserToTheTruthThanOpenCvs) {
  // The sub-pixel line fit against OpenCV's contour corners (no refinement): the paper
  // preset's margin is about 0.2 px against 0.8 px; blur, tilt and lighting must not erase it.
  auto visible = [](const MarkerRecord& r) { return r.fully_visible; };
  const DetectorSummary robust = summarize(select(stress(), "robust", visible));
  const DetectorSummary opencv = summarize(select(stress(), "opencv", visible));
  ASSERT_GT(robust.corner_rms_px.n, 0u);
  ASSERT_GT(opencv.corner_rms_px.n, 0u);
  EXPECT_LT(robust.corner_rms_px.median, opencv.corner_rms_px.median);
}

TEST(AccuracyStress, RobustPoseWithinOnePercentOfDistance) {
  // Issue 2's pose figure (median translation error ≤ 1% of the distance), on the harder frames.
  auto visible = [](const MarkerRecord& r) { return r.fully_visible; };
  const DetectorSummary robust = summarize(select(stress(), "robust", visible));
  ASSERT_GT(robust.translation_error_pct.n, 0u);
  EXPECT_LE(robust.translation_error_pct.median, 1.0);
}

TEST(AccuracyStress, NoDetectorReadsAWrongId) {
  EXPECT_EQ(summarize(select(stress(), "robust")).wrong_ids, 0u);
  EXPECT_EQ(summarize(select(stress(), "opencv")).wrong_ids, 0u);
}

double cornerRms(const EvaluationResult& result, const std::string& detector) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const MarkerRecord* r : select(result, detector))
    if (r->detected) {
      sum += r->corner_rms_px * r->corner_rms_px;
      ++n;
    }
  return n ? std::sqrt(sum / n) : 1e9;
}

bool visible(const MarkerRecord& r) { return r.fully_visible; }

// Robust at or above OpenCV in every 10° band of view angle, and ≥ 99% up to 60°.
void expectRobustNotBelowOpenCvAtAnyViewAngle(const EvaluationResult& result) {
  std::size_t bands = 0;
  for (double lo : viewAngleBands(result, 10.0)) {
    auto inBand = [lo](const MarkerRecord& r) {
      return r.fully_visible && r.view_angle_deg >= lo && r.view_angle_deg < lo + 10.0;
    };
    const DetectorSummary robust = summarize(select(result, "robust", inBand));
    const DetectorSummary opencv = summarize(select(result, "opencv", inBand));
    EXPECT_GE(robust.recall, opencv.recall) << "view angle " << lo << "-" << lo + 10 << " deg, "
                                            << robust.markers << " markers";
    if (lo + 10.0 <= 60.0) {
      EXPECT_GE(robust.recall, 0.99) << "view angle " << lo << "-" << lo + 10 << " deg, "
                                     << robust.detected << "/" << robust.markers;
    }
    ++bands;
  }
  EXPECT_GE(bands, 6u);  // the set spans 0-60 degrees and more
}

// Issue 12's acceptance on the 640×480 frames: each marker subtends 3-15° whatever its
// distance (the preset), so that a band measures the view angle and not the range.
TEST(AccuracyOblique, RobustRecallAtEveryViewAngleAtLeastOpenCvsAndAllUpTo60Degrees) {
  expectRobustNotBelowOpenCvAtAnyViewAngle(oblique());
}

TEST(AccuracyOblique, At1920x1080RobustRecallAtEveryViewAngleAtLeastOpenCvsAndAllUpTo60Degrees) {
  expectRobustNotBelowOpenCvAtAnyViewAngle(obliqueHd());
}

// An oblique set draws each marker to subtend its own angle: the camera height gives the
// side of none of them, and the robust detector searches its range (as with the altitude
// unknown) instead of taking a = f·d/z for the dataset's nominal side.
TEST(AccuracyOblique, TheCameraHeightGivesNoSideToMarkersOfAnotherSideThanTheDatasets) {
  static const PresetEvaluation known(render::Preset::Oblique, 2028, 6, {"robust"}, true);
  ASSERT_EQ(known.result().frames.size(), 6u);
  for (const FrameRecord& f : known.result().frames) EXPECT_FALSE(f.altitude_given) << "frame " << f.frame;
  const auto read = select(known.result(), "robust");
  EXPECT_EQ(summarize(read).detected, summarize(read).markers);
  // The paper set's markers are all of its side: there the height gives a.
  EXPECT_TRUE(std::all_of(paper().frames.begin(), paper().frames.end(),
                          [](const FrameRecord& f) { return f.detector != "robust" || f.altitude_given; }));
}

TEST(AccuracyOblique, RobustReadsNoWrongIdAndCornersWithinAFifthOfAPixelRms) {
  for (const EvaluationResult* r : {&oblique(), &obliqueHd()}) {
    EXPECT_EQ(summarize(select(*r, "robust")).wrong_ids, 0u);
    for (const FalseDetection& f : r->false_detections) EXPECT_NE(f.detector, "robust") << "frame " << f.frame;
    EXPECT_LE(cornerRms(*r, "robust"), 0.2);
  }
}

// Issue 12's acceptance on the harder strokes: stroked recall ≥ 99% with the camera pose
// known (the floor's side range) and unknown: 91/91 both since session 15, when the decoder
// began to sample small markers' cells a pixel inside their edges (89/91 before, the two
// misses markers of 10.6 and 10.8 px).
TEST(AccuracyStrokes, StrokedRecallWithTheAltitudeKnownAndUnknown) {
  for (const EvaluationResult* r : {&strokesKnown(), &strokesUnknown()}) {
    const DetectorSummary s = summarize(select(*r, "robust", [](const MarkerRecord& m) { return m.fully_visible && withStrokes(m); }));
    EXPECT_GE(s.markers, 80u);
    EXPECT_GE(s.recall, 0.99) << s.detected << "/" << s.markers
                              << (r == &strokesKnown() ? " (altitude known)" : " (altitude unknown)");
  }
}

// Clean 94/94 both, no wrong id, pose median within 0.5%, corner RMS 0.178 px (known) and
// 0.182 px (unknown) since session 15, when the refiner's one-sided search began to take
// the sides a smooth stroke bends (0.208 / 0.206 px before; the worst marker, 0.86 px, is
// unchanged: a stroke along a 12 px marker's side that no test tells from the edge).
TEST(AccuracyStrokes, CleanRecallNoWrongIdCornersAndPose) {
  for (const EvaluationResult* r : {&strokesKnown(), &strokesUnknown()}) {
    const char* mode = r == &strokesKnown() ? " (altitude known)" : " (altitude unknown)";
    const DetectorSummary c = summarize(select(*r, "robust", [](const MarkerRecord& m) { return m.fully_visible && clean(m); }));
    EXPECT_GE(c.recall, 0.995) << c.detected << "/" << c.markers << mode;
    EXPECT_EQ(summarize(select(*r, "robust")).wrong_ids, 0u) << mode;
    EXPECT_LE(cornerRms(*r, "robust"), 0.2) << mode;
    EXPECT_LE(summarize(select(*r, "robust", visible)).translation_error_pct.median, 0.5) << mode;
  }
}

TEST(AccuracyStrokes, RobustReadsNoWrongIdWithTheAltitudeKnownOrUnknown) {
  EXPECT_EQ(summarize(select(strokesKnown(), "robust")).wrong_ids, 0u);
  EXPECT_EQ(summarize(select(strokesUnknown(), "robust")).wrong_ids, 0u);
}

TEST(AccuracyViSPBenchmark, AprilTagPosesMeetViSPsTolerances) {
  const std::string dir = airground::test::vispImagesPath("AprilTag/benchmark/640x480");
  AIRGROUND_REQUIRE_VISP_IMAGES(dir);
  auto d = loadDataset(dir);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EvaluationParams p;
  p.detectors = {"apriltag"};
  auto result = evaluateDetectors(*d, p);
  ASSERT_TRUE(result.ok()) << result.error().message;
  // ViSP's catchAprilTag: RMS over the three axes of the translation error (m) and of the θu
  // error (rad), per tag id. RMS over axes = norm/√3; for small errors the θu difference is
  // the rotation angle.
  const std::map<int, double> t_max = {{0, 0.025}, {1, 0.09}, {2, 0.05}, {3, 0.13}, {4, 0.09}};
  const std::map<int, double> r_max = {{0, 0.04}, {1, 0.075}, {2, 0.07}, {3, 0.18}, {4, 0.13}};
  std::size_t checked = 0;
  for (const MarkerRecord* r : select(*result, "apriltag")) {
    const std::string family = d->frames[r->frame].image;
    if (family.find("tag16_05") == std::string::npos && family.find("tag25_09") == std::string::npos &&
        family.find("tag36_11") == std::string::npos && family.find("tag21_07") == std::string::npos)
      continue;  // the families ViSP's test checks in every build
    ASSERT_TRUE(r->detected) << family << " id " << r->id;
    ASSERT_TRUE(r->has_pose);
    EXPECT_LT(r->translation_error_m / std::sqrt(3.0), t_max.at(r->id)) << family << " id " << r->id;
    EXPECT_LT(r->rotation_error_deg * M_PI / 180.0 / std::sqrt(3.0), r_max.at(r->id)) << family << " id " << r->id;
    ++checked;
  }
  EXPECT_EQ(checked, 20u);
}

TEST(AccuracyViSPBenchmark, AprilTagCornersWithinViSPsHalfPixel) {
  const std::string dir = airground::test::vispImagesPath("AprilTag/benchmark/640x480");
  AIRGROUND_REQUIRE_VISP_IMAGES(dir);
  auto d = loadDataset(dir);
  ASSERT_TRUE(d.ok());
  EvaluationParams p;
  p.detectors = {"apriltag"};
  auto result = evaluateDetectors(*d, p);
  ASSERT_TRUE(result.ok());
  for (const MarkerRecord* r : select(*result, "apriltag", [&](const MarkerRecord& m) {
         const std::string& img = d->frames[m.frame].image;
         return img.find("tag36_11") != std::string::npos || img.find("tag25_09") != std::string::npos;
       }))
    EXPECT_LT(r->corner_rms_px, 0.5) << d->frames[r->frame].image << " id " << r->id;
}

// The ArUco detectors read the benchmark's tags through perception's APRILTAG_* dictionaries,
// whose codes are AprilTag's own (OpenCV 4's are turned by 180°): their corners come in
// AprilTag's order and their poses are not turned. Robust's corners are within ViSP's half
// pixel of the truth, in order; OpenCV's are a few tenths inside the edge (its corner offset).
TEST(AccuracyViSPBenchmark, ArucoDetectorsReadTheTagsTheRightWayRound) {
  const std::string dir = airground::test::vispImagesPath("AprilTag/benchmark/640x480");
  AIRGROUND_REQUIRE_VISP_IMAGES(dir);
  auto d = loadDataset(dir);
  ASSERT_TRUE(d.ok());
  EvaluationParams p;
  p.detectors = {"robust", "opencv"};
  p.known_altitude = false;
  auto result = evaluateDetectors(*d, p);
  ASSERT_TRUE(result.ok());
  for (const std::string detector : {"robust", "opencv"}) {
    const DetectorSummary s = summarize(select(*result, detector));
    EXPECT_EQ(s.markers, 15u) << detector;
    EXPECT_EQ(s.detected, s.markers) << detector;
    EXPECT_LT(s.rotation_error_deg.median, 5.0) << detector;
  }
  for (const MarkerRecord* r : select(*result, "robust"))
    EXPECT_LT(r->corner_rms_px, 0.5) << d->frames[r->frame].image << " id " << r->id;
  for (const MarkerRecord* r : select(*result, "opencv"))
    EXPECT_LT(r->corner_rms_px, 1.5) << d->frames[r->frame].image << " id " << r->id;
}

}  // namespace
}  // namespace airground::datasets
