#include "airground/mission/mission_report.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "airground/core/input_file.h"
#include "airground/core/run_program.h"

namespace airground::mission {
namespace fs = std::filesystem;
namespace {

class CsvFile {
public:
  CsvFile(const fs::path& path, const std::string& header) : path_(path), out_(path) { out_ << header << '\n'; }
  template <class... T>
  void row(const char* format, T... values) {
    char line[512];
    std::snprintf(line, sizeof line, format, values...);
    out_ << line << '\n';
  }
  Status close() {
    out_.close();
    if (!out_) return makeError(path_.string() + ": cannot write");
    return okStatus();
  }

private:
  fs::path path_;
  std::ofstream out_;
};

Status writeText(const fs::path& path, const std::string& text) { return writeFileAtomically(path.string(), text); }

Status writeLogs(const fs::path& dir, const MissionRecord& r, const World& world) {
  std::vector<Status> results;
  {
    CsvFile f(dir / "uav.csv", "t,x,y,z,yaw,x_d,y_d,z_d,phase");
    for (const auto& s : r.uav)
      f.row("%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%s", s.t, s.position.x(), s.position.y(), s.position.z(), s.yaw,
            s.desired.x(), s.desired.y(), s.desired.z(), phaseName(s.phase));
    results.push_back(f.close());
  }
  {
    CsvFile f(dir / "ugvs.csv", "t,robot,x,y,yaw,v_cmd,w_cmd");
    for (const auto& [robot, samples] : r.ugvs)
      for (const auto& s : samples)
        f.row("%.4f,%s,%.5f,%.5f,%.5f,%.5f,%.5f", s.t, robot.c_str(), s.position.x(), s.position.y(), s.yaw, s.linear,
              s.angular);
    results.push_back(f.close());
  }
  {
    CsvFile f(dir / "uav_commands.csv", "t,thrust,tau_x,tau_y,tau_z");
    for (const auto& c : r.uav_commands)
      f.row("%.4f,%.5f,%.6f,%.6f,%.6f", toSeconds(c.stamp_ns), c.thrust, c.torque.x, c.torque.y, c.torque.z);
    results.push_back(f.close());
  }
  {
    CsvFile f(dir / "detections.csv", "t,marker_id,x,y,z,reprojection_error_px");
    for (const auto& o : r.observations)
      f.row("%.4f,%d,%.5f,%.5f,%.5f,%.4f", toSeconds(o.stamp_ns), o.marker_id, o.position.x, o.position.y,
            o.position.z, o.reprojection_error_px);
    results.push_back(f.close());
  }
  {
    CsvFile f(dir / "assignments.csv", "t,round,robot,target_id,goal_x,goal_y,park");
    for (const auto& a : r.assignments)
      f.row("%.4f,%u,%s,%d,%.5f,%.5f,%d", toSeconds(a.stamp_ns), a.round, a.robot.c_str(), a.target_id, a.goal.x,
            a.goal.y, a.park ? 1 : 0);
    results.push_back(f.close());
  }
  {
    CsvFile f(dir / "events.csv", "t,event,robot,detail");
    for (const auto& p : r.phases) f.row("%.4f,phase,,%s%s%s", toSeconds(p.stamp_ns), phaseName(p.phase),
                                         p.end_reason.empty() ? "" : ": ", p.end_reason.c_str());
    for (const auto& e : r.task_ends)
      f.row("%.4f,%s,%s,target %d", toSeconds(e.stamp_ns), outcomeName(e.outcome), e.robot.c_str(), e.target_id);
    for (const auto& c : r.collisions) f.row("%.4f,collision,%s,%s", c.t, c.robot.c_str(), c.with.c_str());
    results.push_back(f.close());
  }
  {  // Geometry for the top view: one blank-line-separated block per outline (gnuplot's format).
    CsvFile f(dir / "world_outlines.csv", "x,y,kind");
    auto block = [&](const Polygon& p, const char* kind) {
      for (std::size_t k = 0; k <= p.size(); ++k) f.row("%.4f,%.4f,%s", p[k % p.size()].x(), p[k % p.size()].y(), kind);
      f.row("%s", "");
    };
    block(world.area.boundary, "area");
    for (const auto& o : world.obstacles) block(outline(o), "obstacle");
    results.push_back(f.close());
  }
  {
    CsvFile f(dir / "targets.csv", "id,true_x,true_y,est_x,est_y,est_z,detected");
    std::map<int, const Target*> est;
    for (const auto& t : r.targets.targets) est[t.marker_id] = &t;
    for (const auto& m : world.markers) {
      auto it = est.find(m.id);
      const bool d = it != est.end();
      f.row("%d,%.5f,%.5f,%.5f,%.5f,%.5f,%d", m.id, m.position.x(), m.position.y(), d ? it->second->position.x : NAN,
            d ? it->second->position.y : NAN, d ? it->second->position.z : NAN, d ? 1 : 0);
    }
    results.push_back(f.close());
  }
  for (const auto& s : results)
    if (!s) return s;
  return okStatus();
}

// Paper Fig. 7/9 and Fig. 8 as one gnuplot script, drawn once per terminal.
std::string plotScript(const World& world) {
  std::ostringstream g;
  g << "set datafile separator ','\nset key outside right top\nset grid\n";
  for (const char* terminal : {"pngcairo size 1000,800", "svg size 1000,800 dynamic"}) {
    const std::string ext = std::string(terminal).rfind("png", 0) == 0 ? "png" : "svg";
    g << "set terminal " << terminal << "\n";
    g << "set output 'uav_xyz." << ext << "'\n"
      << "set multiplot layout 3,1 title 'UAV position against the desired trajectory (paper Fig. 7/9)'\n";
    const char* axes[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      g << "set ylabel '" << axes[k] << " [m]'\n" << (k == 2 ? "set xlabel 't [s]'\n" : "unset xlabel\n")
        << "plot 'uav.csv' using 1:" << (2 + k) << " skip 1 with lines lw 2 title '" << axes[k] << "', "
        << "'' using 1:" << (6 + k) << " skip 1 with lines dt 2 lw 2 title '" << axes[k] << "_d'\n";
    }
    g << "unset multiplot\n";
    g << "set output 'top_view." << ext << "'\nset title 'Top view: robot paths, obstacles, targets (paper Fig. 8)'\n"
      << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n";
    g << "plot 'world_outlines.csv' using 1:2 skip 1 with lines lc rgb 'black' title 'area, obstacles'";
    for (const auto& ugv : world.ugvs)
      g << ", 'ugvs.csv' using 3:(strcol(2) eq '" << ugv.name << "' ? $4 : 1/0) skip 1 with lines lw 2 title '"
        << ugv.name << "'";
    g << ", 'uav.csv' using 2:(strcol(9) eq 'reaching' ? $3 : 1/0) skip 1 with lines dt 3 lw 2 title 'UAV (reaching)'"
      << ", 'targets.csv' using 2:3 skip 1 with points pt 6 ps 2 lw 2 title 'true targets'"
      << ", '' using 4:5 skip 1 with points pt 2 ps 2 lw 2 title 'estimated'"
      << ", '' using 2:3:(sprintf('%d', $1)) skip 1 with labels offset 1.5,1.5 notitle\n";
    // `unset size` keeps the ratio: without noratio the next terminal's Fig. 7/9 panels would
    // be drawn at one metre per second (thin strips).
    g << "set size noratio\nunset size\nunset title\n";
  }
  return g.str();
}


std::string reportHtml(const fs::path& dir, const MissionSummary& s, const std::string& summary_json, bool plots) {
  std::ostringstream h;
  char line[256];
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>airground mission</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
       "td,th{border:1px solid #999;padding:2px 8px}pre{background:#f4f4f4;padding:8px;overflow:auto}</style>"
       "</head><body>\n";
  h << "<h1>Mission " << (s.success ? "succeeded" : "did not succeed") << "</h1>\n<p>" << htmlEscape(s.run.end_reason)
    << " &mdash; world " << htmlEscape(s.run.world) << ", seed " << s.run.seed << ", planner " << s.run.planner
    << ", allocator " << s.run.allocator << ", detector " << htmlEscape(s.run.detector) << "</p>\n";
  std::snprintf(line, sizeof line,
                "<p>%d/%zu markers detected, mean estimate error %.1f mm, %d reached, %zu collisions, "
                "UAV tracking RMS %.1f mm along the coverage, %.1f s simulated</p>\n",
                s.markers_detected, s.targets.size(), s.mean_error_mm, s.targets_reached, s.collisions.size(),
                1000.0 * s.coverage_rms_m, s.run.simulated_s);
  h << line;
  if (s.table_i.size() == 2) {
    // The paper's layout, when the world has markers with and without objects in the margin.
    h << "<h2>Markers by objects in their margin (paper Table I)</h2>\n<table><tr><th>Presence of an object in "
         "the markers' margin</th><th>Markers detected</th><th>Mean pose estimation error (mm)</th></tr>\n";
    for (const MarginGroup& g : s.table_i) {
      std::snprintf(line, sizeof line, "<tr><td>%s</td><td>%d/%d</td><td>%.1f</td></tr>\n",
                    g.objects_in_margin ? "Yes" : "No", g.detected, g.total, g.mean_error_mm);
      h << line;
    }
    h << "</table>\n<h2>Markers</h2>\n";
  }
  h << "<table><tr><th>marker</th><th>objects in margin</th><th>detected</th><th>error (mm)</th><th>observations</th>"
       "<th>reached by</th></tr>\n";
  for (const auto& t : s.targets) {
    std::snprintf(line, sizeof line, "<tr><td>%d</td><td>%s</td><td>%s</td><td>%.1f</td><td>%u</td><td>%s</td></tr>\n",
                  t.id, t.objects_in_margin ? "yes" : "no", t.detected ? "yes" : "no", t.error_mm, t.observations,
                  t.reached ? t.reached_by.c_str() : "-");
    h << line;
  }
  h << "</table>\n";
  if (plots) {
    // Inlined, so the page needs neither the network nor the files beside it.
    h << "<h2>UAV trajectory (paper Fig. 7/9)</h2>\n" << readFile(dir / "uav_xyz.svg")
      << "<h2>Top view (paper Fig. 8)</h2>\n" << readFile(dir / "top_view.svg");
  }
  h << "<h2>summary.json</h2>\n<pre>" << htmlEscape(summary_json) << "</pre>\n</body></html>\n";
  return h.str();
}

}  // namespace

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Status prepareReportFolder(const std::string& directory) {
  if (Status folder = prepareOutputFolder(directory); !folder) return makeError("--out " + folder.error().message);
  return okStatus();
}

Status writeMissionReport(const std::string& directory, const MissionRecord& record, const World& world,
                          const MissionSummary& summary, const ReportParams& params) {
  const fs::path dir(directory);
  if (Status folder = prepareReportFolder(directory); !folder) return folder;
  const std::string json = summaryJson(summary, record);
  if (Status s = writeText(dir / "summary.json", json); !s) return s;
  if (Status s = writeLogs(dir, record, world); !s) return s;

  Status plotted = okStatus();
  if (params.plots) {
    if (Status s = writeText(dir / "plots.gp", plotScript(world)); !s) return s;
    const auto ran = runProgram({params.gnuplot, {"plots.gp"}, dir.string(), (dir / "plots.log").string()});
    if (!ran || *ran != 0)
      plotted = makeError(directory + "/plots.gp: " + params.gnuplot + " failed (see plots.log); summary and logs are written");
  }
  if (Status s = writeText(dir / "report.html", reportHtml(dir, summary, json, params.plots && plotted.ok())); !s) return s;
  return plotted;
}

}  // namespace airground::mission
