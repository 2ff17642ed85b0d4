#pragma once
// Writes a mission run's folder: summary.json, CSV logs (time in the first column),
// gnuplot plots as PNG and SVG (paper Fig. 7/9: UAV x, y, z against the desired
// trajectory; Fig. 8: top view of every robot's path with the obstacles, true and
// estimated targets) and report.html, which shows the summary and the plots with no
// network (the SVGs are inlined).
//
// The summary and the CSV logs are written first, so a failure of the plotting tool loses
// nothing: the returned error names what could not be made.

#include <string>

#include "airground/core/result.h"
#include "airground/mission/gcs_node.h"
#include "airground/mission/mission_summary.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct ReportParams {
  std::string gnuplot = "gnuplot";  ///< the plotting program
  bool plots = true;                ///< false: summary and CSV logs only
};

/// `s` with <, > and & escaped for HTML text.
std::string htmlEscape(const std::string& s);
/// The whole file, or an empty string when it cannot be read (an inlined plot that is missing).
std::string readFile(const std::string& path);

/// Creates `directory` if needed and checks that files can be written in it, so that a run
/// is refused before it starts rather than lost after it ends ("--out DIR: ...").
Status prepareReportFolder(const std::string& directory);

/// summary.json and report.html are written atomically (temporary name, then rename): a
/// run killed while writing never leaves one that looks complete.
Status writeMissionReport(const std::string& directory, const MissionRecord& record, const World& world,
                          const MissionSummary& summary, const ReportParams& params = {});

}  // namespace airground::mission
