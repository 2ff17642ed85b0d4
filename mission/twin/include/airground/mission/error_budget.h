#pragma once
// The twin as an instrument (issue 17): which real-world error source makes the mission's
// marker estimates wrong, and by how much. The mission runs with every source of the
// world on, then with each source alone, then with none, over a few seeds; the table is
// the mean and max estimate error of each, and each source's share of the total.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "airground/core/result.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct ErrorBudgetParams {
  int seeds = 3;                 ///< world seeds seed, seed + 1, … (noise, jitter, floor)
  std::string gnuplot = "gnuplot";
};

/// One run configuration of the budget, averaged over the seeds.
struct ErrorBudgetRow {
  std::string source;       ///< "all", a source's field name ("intrinsics.focal", …) or "none"
  std::string size;         ///< the source's size as the world gives it; empty for all / none
  double mean_error_mm = 0.0;  ///< mean over the seeds of the missions' mean estimate error
  double max_error_mm = 0.0;   ///< largest estimate error over the seeds
  int detected = 0;         ///< markers detected, summed over the seeds
  int total = 0;            ///< markers, summed over the seeds
  /// A source's share of the total: its excess over "none" in quadrature (independent
  /// errors add as variances), max(0, e² − e_none²), over the sum of every source's.
  double share = 0.0;
};

struct ErrorBudget {
  std::string world;  ///< as given (a file or "paper_hardware.yaml (built in)")
  int seeds = 0;
  std::vector<ErrorBudgetRow> rows;  ///< "all", each source alone in the world's order, "none"
  std::string largest;               ///< the source with the largest share; empty if none on
};

/// Each source the world turns on, by its field name, with a copy of the sources holding
/// that one alone.
std::vector<std::pair<std::string, ErrorSources>> eachSourceAlone(const ErrorSources& sources);

/// Runs the missions (2 + sources) × seeds: "all", each source of error_sources alone,
/// the motion capture's noise alone (when the world has some: "motion_capture"), and
/// "none" (no error source and no motion-capture noise). Fails when the world has no
/// error source on, or a run cannot start (its message).
Result<ErrorBudget> computeErrorBudget(const World& world, const std::string& world_name, const ErrorBudgetParams& params,
                                       const std::function<void(const std::string&)>& progress = {});

std::string errorBudgetJson(const ErrorBudget& budget);
std::string errorBudgetCsv(const ErrorBudget& budget);
/// The table as text, for the terminal.
std::string errorBudgetTable(const ErrorBudget& budget);

/// error_budget.json, error_budget.csv (written atomically), the bar chart (gnuplot:
/// error_budget.png and .svg) and report.html with the table and the chart inlined. The
/// JSON and CSV stay when gnuplot fails (an error naming the script).
Status writeErrorBudgetReport(const std::string& directory, const ErrorBudget& budget, const ErrorBudgetParams& params);

}  // namespace airground::mission
