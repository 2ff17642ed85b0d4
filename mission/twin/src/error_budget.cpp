#include "airground/mission/error_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "airground/core/input_file.h"
#include "airground/core/run_program.h"
#include "airground/mission/mission_report.h"
#include "airground/mission/mission_runner.h"
#include "airground/mission/twin_camera.h"

namespace airground::mission {
namespace {

namespace fs = std::filesystem;

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// A source's size as the world file writes it.
std::string sizeText(const std::string& source, const ErrorSources& e) {
  if (source == "intrinsics.focal") return number(e.intrinsics_focal);
  if (source == "intrinsics.principal_point") return number(e.intrinsics_principal_point_px) + " px";
  if (source == "extrinsics.rotation_deg") return number(e.extrinsics_rotation_deg) + " deg";
  if (source == "extrinsics.translation") return number(e.extrinsics_translation_m) + " m";
  if (source == "time_offset") return number(e.time_offset_s) + " s";
  if (source == "time_jitter") return number(e.time_jitter_s) + " s";
  if (source == "image_noise") return number(*e.image_noise);
  if (source == "jpeg_quality") return std::to_string(*e.jpeg_quality);
  if (source == "print_scale") return number(e.print_scale);
  if (source == "lighting.gradient") return number(e.lighting_gradient);
  if (source == "lighting.vignetting") return number(e.vignetting);
  if (source == "exposure") return number(*e.exposure_s) + " s";
  if (source == "rolling_shutter") return number(e.rolling_shutter_s) + " s";
  if (source == "marker_tilt") return number(e.marker_tilt_deg) + " deg";
  return "";
}

}  // namespace

std::vector<std::pair<std::string, ErrorSources>> eachSourceAlone(const ErrorSources& e) {
  std::vector<std::pair<std::string, ErrorSources>> alone;
  auto add = [&](const char* name, bool on, auto set) {
    if (!on) return;
    ErrorSources one;
    set(one);
    alone.emplace_back(name, one);
  };
  add("intrinsics.focal", e.intrinsics_focal > 0.0, [&](ErrorSources& o) { o.intrinsics_focal = e.intrinsics_focal; });
  add("intrinsics.principal_point", e.intrinsics_principal_point_px > 0.0,
      [&](ErrorSources& o) { o.intrinsics_principal_point_px = e.intrinsics_principal_point_px; });
  add("extrinsics.rotation_deg", e.extrinsics_rotation_deg > 0.0,
      [&](ErrorSources& o) { o.extrinsics_rotation_deg = e.extrinsics_rotation_deg; });
  add("extrinsics.translation", e.extrinsics_translation_m > 0.0,
      [&](ErrorSources& o) { o.extrinsics_translation_m = e.extrinsics_translation_m; });
  add("time_offset", e.time_offset_s > 0.0, [&](ErrorSources& o) { o.time_offset_s = e.time_offset_s; });
  add("time_jitter", e.time_jitter_s > 0.0, [&](ErrorSources& o) { o.time_jitter_s = e.time_jitter_s; });
  add("image_noise", e.image_noise.has_value(), [&](ErrorSources& o) { o.image_noise = e.image_noise; });
  add("jpeg_quality", e.jpeg_quality.has_value(), [&](ErrorSources& o) { o.jpeg_quality = e.jpeg_quality; });
  add("print_scale", e.print_scale > 0.0, [&](ErrorSources& o) { o.print_scale = e.print_scale; });
  add("lighting.gradient", e.lighting_gradient > 0.0, [&](ErrorSources& o) { o.lighting_gradient = e.lighting_gradient; });
  add("lighting.vignetting", e.vignetting > 0.0, [&](ErrorSources& o) { o.vignetting = e.vignetting; });
  add("exposure", e.exposure_s.has_value(), [&](ErrorSources& o) { o.exposure_s = e.exposure_s; });
  add("rolling_shutter", e.rolling_shutter_s > 0.0, [&](ErrorSources& o) { o.rolling_shutter_s = e.rolling_shutter_s; });
  add("marker_tilt", e.marker_tilt_deg > 0.0, [&](ErrorSources& o) { o.marker_tilt_deg = e.marker_tilt_deg; });
  return alone;
}

Result<ErrorBudget> computeErrorBudget(const World& world, const std::string& world_name, const ErrorBudgetParams& params,
                                       const std::function<void(const std::string&)>& progress) {
  if (params.seeds < 1) return makeError("--seeds: must be at least 1");
  const auto alone = eachSourceAlone(world.error_sources);
  if (alone.empty())
    return makeError(world_name + ": the world turns no error source on (error_sources, docs/mission.md)");
  // The motion capture's noise (motion_capture.position_noise, orientation_noise) is a
  // source too, though not of error_sources: on in "all" and alone, off in the others. (The
  // velocity and rate noise of the motion capture stays: the controllers use it, the marker
  // estimates do not.)
  struct Configuration {
    std::string source;
    ErrorSources sources;
    bool motion_capture_noise;
  };
  std::vector<Configuration> configurations;
  configurations.push_back({"all", world.error_sources, true});
  for (const auto& [name, sources] : alone) configurations.push_back({name, sources, false});
  const MotionCaptureSpec& mocap = world.motion_capture;
  const bool mocap_noise = mocap.position_noise > 0.0 || mocap.orientation_noise > 0.0;
  if (mocap_noise) configurations.push_back({"motion_capture", ErrorSources{}, true});
  configurations.push_back({"none", ErrorSources{}, false});

  ErrorBudget budget;
  budget.world = world_name;
  budget.seeds = params.seeds;
  for (const Configuration& configuration : configurations) {
    const std::string& source = configuration.source;
    ErrorBudgetRow row;
    row.source = source;
    if (source == "motion_capture")
      row.size = number(1000.0 * mocap.position_noise) + " mm / " + number(mocap.orientation_noise) + " rad";
    else if (source != "all" && source != "none")
      row.size = sizeText(source, world.error_sources);
    double sum = 0.0;
    for (int k = 0; k < params.seeds; ++k) {
      World w = world;
      w.seed = world.seed + static_cast<std::uint64_t>(k);
      w.error_sources = configuration.sources;
      if (!configuration.motion_capture_noise) w.motion_capture.position_noise = w.motion_capture.orientation_noise = 0.0;
      if (progress) progress(source + ", seed " + std::to_string(w.seed));
      auto camera = makeTwinCamera(w);
      if (!camera) return camera.error();
      MissionOptions options;
      options.world_name = world_name;
      auto result = runMission(w, options, std::move(*camera));
      if (!result) return result.error();
      const MissionSummary& s = result->summary;
      sum += s.mean_error_mm;
      row.max_error_mm = std::max(row.max_error_mm, s.max_error_mm);
      row.detected += s.markers_detected;
      row.total += static_cast<int>(s.targets.size());
    }
    row.mean_error_mm = sum / params.seeds;
    budget.rows.push_back(row);
  }
  // Shares: each source's excess over "none", in quadrature.
  const double none = budget.rows.back().mean_error_mm;
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < budget.rows.size(); ++i) {
    const double e = budget.rows[i].mean_error_mm;
    budget.rows[i].share = std::max(0.0, e * e - none * none);
    total += budget.rows[i].share;
  }
  double largest = -1.0;
  for (std::size_t i = 1; i + 1 < budget.rows.size(); ++i) {
    budget.rows[i].share = total > 0.0 ? budget.rows[i].share / total : 0.0;
    if (budget.rows[i].share > largest) largest = budget.rows[i].share, budget.largest = budget.rows[i].source;
  }
  return budget;
}

std::string errorBudgetJson(const ErrorBudget& b) {
  using nlohmann::ordered_json;
  auto mm = [](double v) { return std::round(v * 100.0) / 100.0; };
  ordered_json rows = ordered_json::array();
  for (const ErrorBudgetRow& r : b.rows) {
    ordered_json o{{"source", r.source}};
    if (!r.size.empty()) o["size"] = r.size;
    o["mean_error_mm"] = mm(r.mean_error_mm);
    o["max_error_mm"] = mm(r.max_error_mm);
    o["detected"] = r.detected;
    o["total"] = r.total;
    if (r.source != "all" && r.source != "none") o["share"] = std::round(r.share * 1000.0) / 1000.0;
    rows.push_back(o);
  }
  ordered_json j{{"format", "airground-error-budget"}, {"version", 1}, {"world", b.world}, {"seeds", b.seeds},
                 {"largest_source", b.largest}, {"rows", rows}};
  return j.dump(2) + "\n";
}

std::string errorBudgetCsv(const ErrorBudget& b) {
  std::ostringstream csv;
  csv << "source,size,mean_error_mm,max_error_mm,detected,total,share\n";
  for (const ErrorBudgetRow& r : b.rows) {
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%.2f,%.2f,%d,%d,%.3f\n", r.source.c_str(), r.size.c_str(), r.mean_error_mm,
                  r.max_error_mm, r.detected, r.total, r.share);
    csv << line;
  }
  return csv.str();
}

std::string errorBudgetTable(const ErrorBudget& b) {
  std::ostringstream t;
  char line[256];
  std::snprintf(line, sizeof line, "error budget of %s, %d seed%s\n", b.world.c_str(), b.seeds, b.seeds == 1 ? "" : "s");
  t << line;
  std::snprintf(line, sizeof line, "%-28s %-16s %10s %10s %9s %6s\n", "source", "size", "mean (mm)", "max (mm)",
                "detected", "share");
  t << line;
  for (const ErrorBudgetRow& r : b.rows) {
    const std::string share = r.source == "all" || r.source == "none" ? "" : number(std::round(r.share * 1000.0) / 10.0) + "%";
    std::snprintf(line, sizeof line, "%-28s %-16s %10.2f %10.2f %5d/%-3d %6s\n", r.source.c_str(), r.size.c_str(),
                  r.mean_error_mm, r.max_error_mm, r.detected, r.total, share.c_str());
    t << line;
  }
  if (!b.largest.empty()) {
    const auto it = std::find_if(b.rows.begin(), b.rows.end(), [&](const ErrorBudgetRow& r) { return r.source == b.largest; });
    std::snprintf(line, sizeof line, "largest source: %s (%.1f%% of the error's excess over none, in quadrature)\n",
                  b.largest.c_str(), 100.0 * it->share);
    t << line;
  }
  return t.str();
}

Status writeErrorBudgetReport(const std::string& directory, const ErrorBudget& b, const ErrorBudgetParams& params) {
  if (Status folder = prepareReportFolder(directory); !folder) return folder;
  const fs::path dir(directory);
  if (Status s = writeFileAtomically((dir / "error_budget.json").string(), errorBudgetJson(b)); !s) return s;
  const std::string csv = errorBudgetCsv(b);
  if (Status s = writeFileAtomically((dir / "error_budget.csv").string(), csv); !s) return s;
  // The bar chart: mean and max estimate error per configuration.
  std::ostringstream gp;
  gp << "set datafile separator ','\nset style data histograms\nset style histogram clustered gap 1\n"
        "set style fill solid 0.8 border -1\nset ylabel 'estimate error (mm)'\nset xtics rotate by -30 left noenhanced\n"
        "set key top right\nset grid ytics\nset bmargin 7\nset yrange [0:*]\n";
  // A fixed size in both: an SVG that follows its container is squashed by some browsers.
  for (const char* terminal : {"pngcairo size 900,480", "svg size 900,480"}) {
    const std::string ext = std::string(terminal).rfind("png", 0) == 0 ? "png" : "svg";
    gp << "set terminal " << terminal << "\nset output 'error_budget." << ext << "'\n"
       << "plot 'error_budget.csv' every ::1 using 3:xtic(1) title 'mean', '' every ::1 using 4 title 'max'\n"
       << "unset output\n";
  }
  if (Status s = writeFileAtomically((dir / "error_budget.gp").string(), gp.str()); !s) return s;
  const auto ran = runProgram({params.gnuplot, {"error_budget.gp"}, dir.string(), (dir / "error_budget.log").string()});
  const bool plotted = ran && *ran == 0;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>airground error budget</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
       "td,th{border:1px solid #999;padding:2px 8px}</style></head><body>\n"
    << "<h1>Error budget</h1>\n<p>world " << htmlEscape(b.world) << ", " << b.seeds << " seed(s); largest source: "
    << htmlEscape(b.largest.empty() ? "-" : b.largest) << "</p>\n<table><tr><th>source</th><th>size</th>"
    << "<th>mean error (mm)</th><th>max error (mm)</th><th>detected</th><th>share</th></tr>\n";
  for (const ErrorBudgetRow& r : b.rows) {
    char line[512];
    const bool source = r.source != "all" && r.source != "none";
    std::snprintf(line, sizeof line, "<tr><td>%s</td><td>%s</td><td>%.2f</td><td>%.2f</td><td>%d/%d</td><td>%s</td></tr>\n",
                  htmlEscape(r.source).c_str(), htmlEscape(r.size).c_str(), r.mean_error_mm, r.max_error_mm, r.detected,
                  r.total, source ? (number(std::round(r.share * 1000.0) / 10.0) + "%").c_str() : "");
    h << line;
  }
  h << "</table>\n";
  if (plotted) h << "<h2>Mean and max estimate error</h2>\n" << readFile((dir / "error_budget.svg").string());
  h << "</body></html>\n";
  if (Status s = writeFileAtomically((dir / "report.html").string(), h.str()); !s) return s;
  if (!plotted)
    return makeError(directory + "/error_budget.gp: " + params.gnuplot +
                     " failed (see error_budget.log); the JSON, the CSV and report.html are written");
  return okStatus();
}

}  // namespace airground::mission
