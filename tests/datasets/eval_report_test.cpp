#include <gtest/gtest.h>

#include <filesystem>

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

}  // namespace
}  // namespace airground::datasets
