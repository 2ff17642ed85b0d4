#include "airground/mission/error_budget.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "default_world.h"
#include "process_temp_dir.h"

namespace airground::mission {
namespace {

using airground::mission::test::defaultWorld;

TEST(ErrorBudget, TakesEachSourceTheWorldTurnsOnAloneInTheWorldsOrder) {
  ErrorSources e;
  e.intrinsics_focal = 0.02;
  e.time_offset_s = 0.1;
  e.jpeg_quality = 70;
  const auto alone = eachSourceAlone(e);
  ASSERT_EQ(alone.size(), 3u);
  EXPECT_EQ(alone[0].first, "intrinsics.focal");
  EXPECT_DOUBLE_EQ(alone[0].second.intrinsics_focal, 0.02);
  EXPECT_EQ(alone[0].second.time_offset_s, 0.0);
  EXPECT_FALSE(alone[0].second.jpeg_quality.has_value());
  EXPECT_EQ(alone[1].first, "time_offset");
  EXPECT_EQ(alone[2].first, "jpeg_quality");
  EXPECT_EQ(alone[2].second.jpeg_quality, 70);
  EXPECT_EQ(alone[2].second.intrinsics_focal, 0.0);
  EXPECT_TRUE(eachSourceAlone(ErrorSources{}).empty());
}

TEST(ErrorBudget, RefusesAWorldWithoutASource) {
  const auto budget = computeErrorBudget(defaultWorld(), "w.yaml", {});
  ASSERT_FALSE(budget.ok());
  EXPECT_EQ(budget.error().message, "w.yaml: the world turns no error source on (error_sources, docs/mission.md)");
}

// Two sources over the first 40 s of the default world (the markers found by then), one
// seed: a 4% focal error against a little more sensor noise. The focal error moves every
// estimate by centimetres, the noise by a fraction of a millimetre: it is the largest.
TEST(ErrorBudget, NamesTheLargestSourceAndWritesTheTableTheChartAndTheReport) {
  World world = defaultWorld();
  world.mission.time_limit = 40.0;
  world.error_sources.intrinsics_focal = 0.04;
  world.error_sources.image_noise = 3.0;
  ErrorBudgetParams params;
  params.seeds = 1;
  const auto budget = computeErrorBudget(world, "w.yaml", params);
  ASSERT_TRUE(budget.ok()) << budget.error().message;
  // The world's motion-capture noise (1 mm, 0.002 rad) is a source of its own, off in "none".
  ASSERT_EQ(budget->rows.size(), 5u);
  EXPECT_EQ(budget->rows[0].source, "all");
  EXPECT_EQ(budget->rows[1].source, "intrinsics.focal");
  EXPECT_EQ(budget->rows[2].source, "image_noise");
  EXPECT_EQ(budget->rows[3].source, "motion_capture");
  EXPECT_EQ(budget->rows[3].size, "1 mm / 0.002 rad");
  EXPECT_EQ(budget->rows[4].source, "none");
  EXPECT_EQ(budget->largest, "intrinsics.focal");
  EXPECT_GT(budget->rows[1].share, 0.9);
  EXPECT_NEAR(budget->rows[1].share + budget->rows[2].share + budget->rows[3].share, 1.0, 1e-9);
  EXPECT_GT(budget->rows[1].mean_error_mm, 2.0 * budget->rows[4].mean_error_mm);
  // Without any noise the twin's estimates are better than with the motion capture's alone.
  EXPECT_LT(budget->rows[4].mean_error_mm, budget->rows[3].mean_error_mm);
  EXPECT_GT(budget->rows[0].detected, 0);

  const auto dir = airground::test::uniqueTempDir("error_budget");
  const Status written = writeErrorBudgetReport(dir.string(), *budget, params);
  ASSERT_TRUE(written.ok()) << written.error().message;
  for (const char* file : {"error_budget.json", "error_budget.csv", "error_budget.png", "error_budget.svg", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  std::ifstream in(dir / "error_budget.json");
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["format"], "airground-error-budget");
  EXPECT_EQ(json["largest_source"], "intrinsics.focal");
  EXPECT_EQ(json["rows"].size(), 5u);
  EXPECT_EQ(json["rows"][1]["size"], "0.04");
  std::ifstream csv(dir / "error_budget.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "source,size,mean_error_mm,max_error_mm,detected,total,share");
  // One row per configuration, each of 7 fields (a size with a comma would shift the
  // chart's columns).
  int csv_rows = 0;
  for (std::string row; std::getline(csv, row); ++csv_rows)
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 6) << row;
  EXPECT_EQ(csv_rows, 5);
  std::stringstream html;
  html << std::ifstream(dir / "report.html").rdbuf();
  EXPECT_NE(html.str().find("<svg"), std::string::npos);
  EXPECT_NE(html.str().find("largest source: intrinsics.focal"), std::string::npos);
}

}  // namespace
}  // namespace airground::mission
