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

Status writeMissionReport(const std::string& directory, const MissionRecord& record, const World& world,
                          const MissionSummary& summary, const ReportParams& params = {});

}  // namespace airground::mission
