#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include "process_temp_dir.h"
#include "airground/datasets/detection_evaluation.h"
#include "eval_report.h"

namespace airground::datasets {
namespace {
namespace fs = std::filesystem;

/// What evaluateDetectors gives for two frames of a recording (no ground truth).
EvaluationResult detectionsOnly() {
  EvaluationResult r;
  r.detectors = {"robust", "opencv"};
  r.dataset = "recording";
  for (const std::string& d : r.detectors)
    for (std::size_t f = 0; f < 2; ++f) {
      FrameRecord fr;
      fr.detector = d;
      fr.frame = f;
      fr.detect_ms = 1.0 + f;
      fr.detections = 2;
      fr.ids = {3, 7};
      r.frames.push_back(fr);
    }
  return r;
}

TEST(EvaluationReport, DetectionsOnlyTableSaysNotApplicableForWhatNeedsTruth) {
  const std::string table = evaluationTable(detectionsOnly(), EvaluationParams{});
  EXPECT_NE(table.find("detections per frame                      2.00"), std::string::npos) << table;
  EXPECT_NE(table.find("recall                                    n/a"), std::string::npos) << table;
  EXPECT_NE(table.find("precision                                 n/a"), std::string::npos) << table;
  EXPECT_EQ(table.find("by perturbation"), std::string::npos) << table;  // nothing to break down
}

TEST(EvaluationReport, DetectionsOnlyReportWritesEveryFileAndItsPlots) {
  const fs::path dir = airground::test::uniqueTempDir("report");
  const Status written = writeEvaluationReport(dir.string(), detectionsOnly(), EvaluationParams{});
  ASSERT_TRUE(written.ok()) << written.error().message;
  for (const char* f : {"summary.csv", "frames.csv", "report.md", "report.json", "recall_vs_distance.png",
                        "corner_error.svg", "pose_error.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

/// The robust detector on one frame with ground truth, and no marker yet.
EvaluationResult oneRobustFrame() {
  EvaluationResult r;
  r.detectors = {"robust"};
  r.dataset = "synthetic";
  FrameRecord f;
  f.detector = "robust";
  f.has_truth = true;
  r.frames = {f};
  return r;
}

/// One frame with a fully visible marker found and a partial one missed.
EvaluationResult withAPartialMarker() {
  EvaluationResult r = oneRobustFrame();
  r.frames[0].altitude_given = true;
  r.frames[0].detections = 1;
  MarkerRecord seen, cut;
  seen.detector = cut.detector = "robust";
  seen.fully_visible = seen.detected = seen.has_pose = true;
  seen.corner_rms_px = 0.3;
  seen.translation_error_m = 0.004;
  seen.translation_error_pct = 0.4;
  seen.distance_m = cut.distance_m = 1.1;
  cut.perturbations = {"truncated"};
  r.markers = {seen, cut};
  return r;
}

TEST(EvaluationReport, TableShowsOverallRecallOfFullyVisibleMarkersAndAPartialRow) {
  const std::string table = evaluationTable(withAPartialMarker(), EvaluationParams{});
  EXPECT_NE(table.find("markers fully in view                     1 "), std::string::npos) << table;
  EXPECT_NE(table.find("recall                                    100.0%"), std::string::npos) << table;
  EXPECT_NE(table.find("partial markers: n, recall                1, 0.0%"), std::string::npos) << table;
  EXPECT_NE(table.find("  truncated (n=1)"), std::string::npos) << table;  // the breakdown stays
}

TEST(EvaluationReport, JsonAndCsvCarryThePartialRow) {
  const EvaluationResult r = withAPartialMarker();
  const nlohmann::json j = evaluationJson(r, EvaluationParams{});
  EXPECT_EQ(j["detectors"]["robust"]["overall"]["markers"], 1);
  EXPECT_EQ(j["detectors"]["robust"]["partial"]["markers"], 1);
  EXPECT_EQ(j["detectors"]["robust"]["partial"]["recall"], 0.0);
  const fs::path dir = airground::test::uniqueTempDir("report_partial");
  ASSERT_TRUE(writeEvaluationReport(dir.string(), r, EvaluationParams{}).ok());
  std::ifstream csv(dir / "summary.csv");
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("robust,overall,fully_visible,1,1,1,"), std::string::npos) << text;
  EXPECT_NE(text.find("robust,overall,partial,1,0,0,"), std::string::npos) << text;
  std::ifstream md(dir / "report.md");
  const std::string markdown((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(markdown.find("| partial markers: n, recall | 1, 0.0% |"), std::string::npos) << markdown;
}

TEST(EvaluationReport, CornerOffsetIsInTheTableTheJsonAndBothCsvFiles) {
  EvaluationResult r = withAPartialMarker();
  r.markers[0].corner_offset_px = -0.625;
  EXPECT_NE(evaluationTable(r, EvaluationParams{}).find("corner offset px (mean/median/p95)        -0.625 / -0.625 / -0.625"),
            std::string::npos)
      << evaluationTable(r, EvaluationParams{});
  EXPECT_EQ(evaluationJson(r, EvaluationParams{})["detectors"]["robust"]["overall"]["corner_offset_px"]["median"], -0.625);
  const fs::path dir = airground::test::uniqueTempDir("report_offset");
  ASSERT_TRUE(writeEvaluationReport(dir.string(), r, EvaluationParams{}).ok());
  auto read = [&](const char* name) {
    std::ifstream f(dir / name);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  const std::string summary = read("summary.csv"), markers = read("markers.csv");
  EXPECT_NE(summary.find(",corner_rms_px_p95,corner_offset_px_mean,corner_offset_px_median,"), std::string::npos);
  EXPECT_NE(summary.find("robust,overall,fully_visible,1,1,1,0,0.3,0.3,0.3,-0.625,-0.625,"), std::string::npos) << summary;
  EXPECT_NE(markers.find(",corner_rms_px,corner_offset_px,"), std::string::npos);
  EXPECT_NE(markers.find(",0.3,-0.625,"), std::string::npos) << markers;
}

TEST(EvaluationReport, AltitudeModeIsInTheTableTheMarkdownAndTheJson) {
  const EvaluationResult r = withAPartialMarker();
  EvaluationParams known;
  EXPECT_NE(evaluationTable(r, known).find("altitude known"), std::string::npos);
  EXPECT_NE(evaluationMarkdown(r, known).find("Altitude: known"), std::string::npos);
  EvaluationParams erred;
  erred.altitude_error_pct = 60.0;
  erred.altitude_error_seed = 7;
  const std::string table = evaluationTable(r, erred);
  EXPECT_NE(table.find("altitude known"), std::string::npos) << table;
  EXPECT_NE(table.find("+-60.0% error per frame, seed 7"), std::string::npos) << table;
  const nlohmann::json j = evaluationJson(r, erred);
  EXPECT_EQ(j["known_altitude"], true);
  EXPECT_EQ(j["altitude_error_pct"], 60.0);
  EXPECT_EQ(j["altitude_error_seed"], 7);
  EvaluationParams unknown;
  unknown.known_altitude = false;
  EXPECT_NE(evaluationTable(r, unknown).find("altitude unknown"), std::string::npos);
  EXPECT_EQ(evaluationJson(r, unknown)["known_altitude"], false);
}

TEST(EvaluationReport, AltitudeIsUnknownWhereNoFrameGaveIt) {
  EvaluationResult r = withAPartialMarker();
  EvaluationParams known;
  r.frames[0].altitude_given = false;  // e.g. a folder of images: no camera height
  const std::string table = evaluationTable(r, known);
  EXPECT_NE(table.find("altitude unknown (no frame gives a camera height"), std::string::npos) << table;
  EXPECT_EQ(evaluationJson(r, known)["known_altitude"], false);
  r.frames.push_back(r.frames[0]);
  r.frames[1].altitude_given = true;
  EXPECT_NE(evaluationTable(r, known).find("on 1 of 2 frames"), std::string::npos) << evaluationTable(r, known);
  EXPECT_EQ(evaluationJson(r, known)["known_altitude"], true);
}

// The altitude is the robust detector's input only: an evaluation of the other detectors
// says it was not used, whether or not the frames give a camera height.
TEST(EvaluationReport, AltitudeIsNotUsedWithoutTheRobustDetector) {
  EvaluationResult r = withAPartialMarker();
  r.detectors = {"opencv"};
  r.frames[0].detector = "opencv";
  for (MarkerRecord& m : r.markers) m.detector = "opencv";
  for (const bool known : {true, false}) {
    EvaluationParams params;
    params.known_altitude = known;
    const std::string table = evaluationTable(r, params);
    EXPECT_NE(table.find("altitude not used (only the robust detector takes it"), std::string::npos) << table;
    EXPECT_EQ(evaluationJson(r, params)["known_altitude"], false);
  }
}

TEST(EvaluationReport, PlotsAreDrawnInAFolderWhoseNameHasAQuoteAndASpace) {
  const fs::path dir = airground::test::uniqueTempDir("report") / "it's a report";
  const Status written = writeEvaluationReport(dir.string(), withAPartialMarker(), EvaluationParams{});
  ASSERT_TRUE(written.ok()) << written.error().message;
  for (const char* f : {"recall_vs_distance.png", "recall_vs_distance.svg", "corner_error.png", "pose_error.svg"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

TEST(EvaluationReport, BreaksRecallDownByMarkerSideAndByPerturbationFrom10Px) {
  EvaluationResult r = oneRobustFrame();
  // A stroked marker of 8 px missed, one of 11 px read, a clean one of 25 px read and one of 260 px missed.
  for (const auto& [side, detected, stroked] : {std::tuple{8.0, false, true}, std::tuple{11.0, true, true},
                                                std::tuple{25.0, true, false}, std::tuple{260.0, false, false}}) {
    MarkerRecord m;
    m.detector = "robust";
    m.fully_visible = true;
    m.side_px = side;
    m.detected = detected;
    if (stroked) m.perturbations = {"strokes"};
    r.markers.push_back(m);
  }
  const std::string table = evaluationTable(r, EvaluationParams{});
  EXPECT_NE(table.find("by marker side (px"), std::string::npos) << table;
  EXPECT_NE(table.find("  0-10 (n=1)                              0.0%"), std::string::npos) << table;
  EXPECT_NE(table.find("  10-12.5 (n=1)                           100.0%"), std::string::npos) << table;
  EXPECT_NE(table.find("  20-30 (n=1)                             100.0%"), std::string::npos) << table;
  EXPECT_NE(table.find("  200- (n=1)                              0.0%"), std::string::npos) << table;
  EXPECT_EQ(table.find("  12.5-15 ("), std::string::npos) << table;  // no marker there, no row
  // Of the stroked markers, only the one of 11 px counts from 10 px: all read.
  EXPECT_NE(table.find("by perturbation, markers of 10 px and more"), std::string::npos) << table;
  const std::size_t from_10 = table.find("by perturbation, markers of 10 px and more");
  EXPECT_NE(table.find("  strokes (n=1)                           100.0%", from_10), std::string::npos) << table;
  EXPECT_NE(table.find("  strokes (n=2)                           50.0%"), std::string::npos) << table;
  const nlohmann::json j = evaluationJson(r, EvaluationParams{});
  EXPECT_EQ(j["detectors"]["robust"]["by_side_px"]["10-12.5"]["recall"], 1.0);
  EXPECT_EQ(j["detectors"]["robust"]["by_side_px"]["0-10"]["markers"], 1);
  EXPECT_EQ(j["detectors"]["robust"]["by_perturbation_from_10px"]["clean"]["recall"], 0.5);
  // A perturbation with no marker of 10 px or more has no row there.
  r.markers[1].perturbations = {"truncated"};  // the 11 px one
  const std::string again = evaluationTable(r, EvaluationParams{});
  EXPECT_NE(again.find("  strokes (n=1)                           0.0%"), std::string::npos) << again;  // the 8 px one
  EXPECT_EQ(again.find("  strokes (n=0)"), std::string::npos) << again;
}

}  // namespace
}  // namespace airground::datasets
