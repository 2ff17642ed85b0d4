#include "eval_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "airground/core/input_file.h"
#include "airground/core/run_program.h"
#include "airground/perception/robust_marker_detector.h"

namespace airground::datasets {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json statJson(const Statistic& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"median", s.median}, {"p95", s.p95}};
}

json summaryJson(const DetectorSummary& s) {
  return {{"markers", s.markers},
          {"detected", s.detected},
          {"recall", s.recall},
          {"wrong_ids", s.wrong_ids},
          {"corner_rms_px", statJson(s.corner_rms_px)},
          {"corner_offset_px", statJson(s.corner_offset_px)},
          {"translation_error_mm", statJson(s.translation_error_mm)},
          {"translation_error_pct", statJson(s.translation_error_pct)},
          {"rotation_error_deg", statJson(s.rotation_error_deg)}};
}

std::string bandName(double lo, double band) {
  char b[64];
  std::snprintf(b, sizeof b, "%.2f-%.2f", lo, lo + band);
  return b;
}

std::string sectionTitle(const std::string& section) {
  if (section == "distance_m") return "distance (m)";
  if (section == "view_angle_deg") return "view angle (deg from head-on)";
  if (section == "side_px") return "marker side (px, mean of the true outline's sides)";
  if (section == "perturbation_from_10px") return "perturbation, markers of 10 px and more";
  return section;
}

/// The breakdown groups: (section, key, predicate).
struct Group {
  std::string section, key;
  std::function<bool(const MarkerRecord&)> keep;
};

std::vector<Group> groups(const EvaluationResult& result, const EvaluationParams& params) {
  std::vector<Group> g;
  for (const std::string& p : perturbationGroups(result))
    g.push_back({"perturbation", p, [p](const MarkerRecord& r) { return inPerturbationGroup(r, p); }});
  for (double lo : distanceBands(result, params.distance_band_m)) {
    const double band = params.distance_band_m;
    g.push_back({"distance_m", bandName(lo, band), [lo, band](const MarkerRecord& r) {
                   return r.distance_m >= lo && r.distance_m < lo + band;
                 }});
  }
  // By side in pixels, in bands that narrow where recall falls: blur and pixel sampling
  // make markers under about 10 px unreadable, and the robust detector, given no size,
  // searches from at least 10 px (perception::kSmallestSearchedSidePx). The perturbation
  // groups again for the markers of 10 px and more (those that hold any).
  static constexpr double kSideEdges[] = {0.0, 10.0, 12.5, 15.0, 20.0, 30.0, 50.0, 100.0, 200.0, HUGE_VAL};
  for (std::size_t b = 0; b + 1 < std::size(kSideEdges); ++b) {
    const double lo = kSideEdges[b], hi = kSideEdges[b + 1];
    const auto in = [lo, hi](const MarkerRecord& r) { return r.side_px >= lo && r.side_px < hi; };
    if (std::none_of(result.markers.begin(), result.markers.end(), in)) continue;
    char key[32];
    if (std::isinf(hi)) std::snprintf(key, sizeof key, "%g-", lo);
    else std::snprintf(key, sizeof key, "%g-%g", lo, hi);
    g.push_back({"side_px", key, in});
  }
  for (const std::string& p : perturbationGroups(result)) {
    const auto in = [p](const MarkerRecord& r) {
      return r.side_px >= perception::kSmallestSearchedSidePx && inPerturbationGroup(r, p);
    };
    if (std::any_of(result.markers.begin(), result.markers.end(), in)) g.push_back({"perturbation_from_10px", p, in});
  }
  // By view angle only where the views differ (an oblique set); a downward set has one band.
  const std::vector<double> angles = viewAngleBands(result, params.view_angle_band_deg);
  if (angles.size() > 1) {
    for (double lo : angles) {
      const double band = params.view_angle_band_deg;
      char key[32];
      std::snprintf(key, sizeof key, "%.0f-%.0f", lo, lo + band);
      g.push_back({"view_angle_deg", key, [lo, band](const MarkerRecord& r) {
                     return r.view_angle_deg >= lo && r.view_angle_deg < lo + band;
                   }});
    }
  }
  return g;
}

bool ran(const EvaluationResult& result, const std::string& detector) {
  for (const FrameRecord& f : result.frames)
    if (f.detector == detector) return true;
  return false;
}

std::string pct(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f%%", 100.0 * x);
  return b;
}
std::string num(double x, int digits = 3) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}
std::string stat3(const Statistic& s, int digits = 3) {
  if (!s.n) return "-";
  return num(s.mean, digits) + " / " + num(s.median, digits) + " / " + num(s.p95, digits);
}

/// Rows of the overall comparison: (label, value per detector).
std::vector<std::pair<std::string, std::vector<std::string>>> overallRows(const EvaluationResult& result) {
  std::vector<std::pair<std::string, std::vector<std::string>>> rows = {
      {"frames", {}}, {"detections per frame", {}}, {"markers fully in view", {}}, {"recall", {}},
      {"partial markers: n, recall", {}}, {"precision", {}}, {"wrong ids", {}},
      {"corner RMS px (mean/median/p95)", {}}, {"corner offset px (mean/median/p95)", {}},
      {"translation error mm (mean/median/p95)", {}},
      {"translation error % of distance", {}}, {"rotation error deg", {}},
      {"fused position error mm (mean fusion)", {}}, {"fused position error mm (robust fusion)", {}},
      {"latency ms (median / p95)", {}}};
  for (const std::string& d : result.detectors) {
    const bool has = ran(result, d);
    const DetectorOverall o = overall(result, d);
    const DetectorSummary& s = o.summary;
    std::vector<std::string> v = {
        std::to_string(o.frames), o.frames ? num(static_cast<double>(o.detections_all_frames) / o.frames, 2) : "n/a",
        std::to_string(s.markers), has && s.markers ? pct(s.recall) : "n/a",
        std::to_string(o.partial.markers) + (has && o.partial.markers ? ", " + pct(o.partial.recall) : ""),
        has && o.detections ? pct(o.precision) : "n/a",
        has && s.markers + o.partial.markers ? std::to_string(s.wrong_ids + o.partial.wrong_ids) : "n/a",
        stat3(s.corner_rms_px), stat3(s.corner_offset_px), stat3(s.translation_error_mm, 1),
        stat3(s.translation_error_pct, 2), stat3(s.rotation_error_deg, 2), stat3(o.fused_mean_error_mm, 1),
        stat3(o.fused_robust_error_mm, 1),
        o.latency_ms.n ? num(o.latency_ms.median, 2) + " / " + num(o.latency_ms.p95, 2) : "n/a"};
    for (std::size_t k = 0; k < rows.size(); ++k) rows[k].second.push_back(v[k]);
  }
  return rows;
}

/// How the robust detector learnt the marker side, for the reports' headers.
/// The robust detector's frames, and those where it was given the altitude.
std::pair<std::size_t, std::size_t> robustFramesWithAltitude(const EvaluationResult& result) {
  std::size_t robust = 0, given = 0;
  for (const FrameRecord& f : result.frames) {
    if (f.detector != "robust") continue;
    ++robust;
    given += f.altitude_given;
  }
  return {robust, given};
}

/// Whether the robust detector was given the altitude: asked for, and possible on some frame
/// (a folder of images or a recording has no camera height). Without the robust detector no
/// detector was given it.
bool altitudeKnown(const EvaluationResult& result, const EvaluationParams& params) {
  const auto [robust, given] = robustFramesWithAltitude(result);
  return params.known_altitude && robust > 0 && given > 0;
}

std::string altitudeMode(const EvaluationResult& result, const EvaluationParams& params) {
  const auto [robust, given] = robustFramesWithAltitude(result);
  if (robust == 0) return "not used (only the robust detector takes it, and it did not run)";
  if (!params.known_altitude) return "unknown (the robust detector searches its side range)";
  if (!altitudeKnown(result, params))
    return "unknown (no frame gives a camera height, with markers of the dataset's side: the robust detector "
           "searches its side range)";
  std::string mode = "known (robust detector given a = f*d/z from the camera height";
  if (params.altitude_error_pct > 0.0)
    mode += ", with a uniform +-" + num(params.altitude_error_pct, 1) + "% error per frame, seed " +
            std::to_string(params.altitude_error_seed);
  if (given < robust)
    mode += "; on " + std::to_string(given) + " of " + std::to_string(robust) +
            " frames, the others (no camera height, or markers of another side than the dataset's) searched its side "
            "range";
  return mode + ")";
}

std::string pad(const std::string& s, std::size_t w) {
  // Pads by characters, counting UTF-8 continuation bytes as nothing.
  std::size_t len = 0;
  for (unsigned char c : s) len += (c & 0xC0) != 0x80;
  return s + std::string(w > len ? w - len : 0, ' ');
}

}  // namespace

json evaluationJson(const EvaluationResult& result, const EvaluationParams& params) {
  json j;
  j["dataset"] = result.dataset;
  j["skipped"] = result.skipped;
  j["notes"] = result.notes;
  j["known_altitude"] = altitudeKnown(result, params);
  j["altitude_error_pct"] = params.altitude_error_pct;
  j["altitude_error_seed"] = params.altitude_error_seed;
  j["altitude"] = altitudeMode(result, params);
  json dets = json::object();
  const auto gs = groups(result, params);
  for (const std::string& d : result.detectors) {
    const DetectorOverall o = overall(result, d);
    json dj;
    dj["ran"] = ran(result, d);
    dj["overall"] = summaryJson(o.summary);
    dj["overall"]["frames"] = o.frames;
    dj["overall"]["detections_all_frames"] = o.detections_all_frames;
    dj["overall"]["detections"] = o.detections;
    dj["overall"]["false_detections"] = o.false_detections;
    dj["overall"]["precision"] = o.precision;
    dj["overall"]["latency_ms"] = statJson(o.latency_ms);
    dj["overall"]["fused_mean_error_mm"] = statJson(o.fused_mean_error_mm);
    dj["overall"]["fused_robust_error_mm"] = statJson(o.fused_robust_error_mm);
    dj["overall"]["markers_selection"] = "fully_visible";
    dj["partial"] = summaryJson(o.partial);  // markers not fully visible
    for (const Group& g : gs) dj["by_" + g.section][g.key] = summaryJson(summarize(select(result, d, g.keep)));
    json fused = json::array();
    for (const FusedMarkerRecord& f : result.fused)
      if (f.detector == d)
        fused.push_back({{"id", f.id}, {"observations", f.observations},
                         {"mean_error_mm", f.mean_error_m * 1000}, {"robust_error_mm", f.robust_error_m * 1000}});
    dj["fused_per_marker"] = fused;
    dets[d] = dj;
  }
  j["detectors"] = dets;
  return j;
}

std::string evaluationTable(const EvaluationResult& result, const EvaluationParams& params) {
  std::ostringstream out;
  const auto rows = overallRows(result);
  std::size_t w0 = 42;  // the label column: room for the longest label and two spaces
  for (const auto& row : rows) w0 = std::max(w0, row.first.size() + 2);
  const std::size_t w = 27;
  out << "dataset " << result.dataset << "\n";
  out << "altitude " << altitudeMode(result, params) << "\n";
  out << "overall rows: fully visible markers; partial: cut by the border or occluded; breakdowns: all markers\n";
  out << pad("", w0);
  for (const std::string& d : result.detectors) out << pad(d, w);
  out << "\n";
  for (const auto& [label, values] : rows) {
    out << pad(label, w0);
    for (const std::string& v : values) out << pad(v, w);
    out << "\n";
  }
  std::string section;
  for (const Group& g : groups(result, params)) {
    if (g.section != section) {
      section = g.section;
      out << "\nby " << sectionTitle(section)
          << ": recall, wrong ids, corner RMS median px, translation error median %\n";
    }
    const auto first = select(result, result.detectors.front(), g.keep);
    out << pad("  " + g.key + " (n=" + std::to_string(first.size()) + ")", w0);
    for (const std::string& d : result.detectors) {
      const DetectorSummary s = summarize(select(result, d, g.keep));
      out << pad(ran(result, d) ? pct(s.recall) + " " + std::to_string(s.wrong_ids) + " " +
                                      (s.corner_rms_px.n ? num(s.corner_rms_px.median) : "-") + " " +
                                      (s.translation_error_pct.n ? num(s.translation_error_pct.median, 2) : "-")
                                : "n/a",
                 w);
    }
    out << "\n";
  }
  for (const std::string& n : result.notes) out << "note: " << n << "\n";
  for (const std::string& s : result.skipped) out << "skipped: " << s << "\n";
  return out.str();
}

std::string evaluationMarkdown(const EvaluationResult& result, const EvaluationParams& params) {
  std::ostringstream out;
  out << "# Detection evaluation\n\nDataset: `" << result.dataset << "`\n\nAltitude: " << altitudeMode(result, params)
      << "\n\nOverall rows count the fully visible markers; partial ones (cut by the image border or "
         "occluded) have their own row; the breakdowns count every marker.\n\n| |";
  for (const std::string& d : result.detectors) out << " " << d << " |";
  out << "\n|---|";
  for (std::size_t k = 0; k < result.detectors.size(); ++k) out << "---|";
  out << "\n";
  for (const auto& [label, values] : overallRows(result)) {
    out << "| " << label << " |";
    for (const std::string& v : values) out << " " << v << " |";
    out << "\n";
  }
  std::string section;
  for (const Group& g : groups(result, params)) {
    if (g.section != section) {
      section = g.section;
      out << "\n## By " << sectionTitle(section)
          << "\n\nrecall · wrong ids · corner RMS median (px) · translation error median (%)\n\n| group |";
      for (const std::string& d : result.detectors) out << " " << d << " |";
      out << "\n|---|";
      for (std::size_t k = 0; k < result.detectors.size(); ++k) out << "---|";
      out << "\n";
    }
    out << "| " << g.key << " (n=" << select(result, result.detectors.front(), g.keep).size() << ") |";
    for (const std::string& d : result.detectors) {
      const DetectorSummary s = summarize(select(result, d, g.keep));
      out << " " << (ran(result, d) ? pct(s.recall) + " · " + std::to_string(s.wrong_ids) + " · " +
                                          (s.corner_rms_px.n ? num(s.corner_rms_px.median) : "-") + " · " +
                                          (s.translation_error_pct.n ? num(s.translation_error_pct.median, 2) : "-")
                                    : "n/a")
          << " |";
    }
    out << "\n";
  }
  if (!result.notes.empty() || !result.skipped.empty()) out << "\n";
  for (const std::string& n : result.notes) out << "- note: " << n << "\n";
  for (const std::string& s : result.skipped) out << "- skipped: " << s << "\n";
  out << "\n![recall vs distance](recall_vs_distance.svg)\n![corner error](corner_error.svg)\n"
         "![pose error](pose_error.svg)\n";
  return out.str();
}

Status writeEvaluationReport(const std::string& dir, const EvaluationResult& result,
                             const EvaluationParams& params) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(dir + ": cannot create (" + ec.message() + ")");
  auto file = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
  // Each file is written whole or not at all (a temporary name, then a rename).
  std::string write_error;
  auto put = [&](const std::string& name, const std::ostringstream& content) {
    const Status written = writeFileAtomically(file(name), content.str());
    if (!written && write_error.empty()) write_error = written.error().message;
  };
  {
    std::ostringstream f;
    f << "detector,section,group,markers,detected,recall,wrong_ids,corner_rms_px_mean,corner_rms_px_median,"
         "corner_rms_px_p95,corner_offset_px_mean,corner_offset_px_median,translation_error_mm_mean,translation_error_mm_median,translation_error_mm_p95,"
         "translation_error_pct_median,rotation_error_deg_mean,rotation_error_deg_median,rotation_error_deg_p95\n";
    auto row = [&](const std::string& d, const std::string& sec, const std::string& key, const DetectorSummary& s) {
      f << d << "," << sec << "," << key << "," << s.markers << "," << s.detected << "," << s.recall << ","
        << s.wrong_ids << "," << s.corner_rms_px.mean << "," << s.corner_rms_px.median << ","
        << s.corner_rms_px.p95 << "," << s.corner_offset_px.mean << "," << s.corner_offset_px.median << ","
        << s.translation_error_mm.mean << "," << s.translation_error_mm.median
        << "," << s.translation_error_mm.p95 << "," << s.translation_error_pct.median << ","
        << s.rotation_error_deg.mean << "," << s.rotation_error_deg.median << "," << s.rotation_error_deg.p95 << "\n";
    };
    for (const std::string& d : result.detectors) {
      const DetectorOverall o = overall(result, d);
      row(d, "overall", "fully_visible", o.summary);
      row(d, "overall", "partial", o.partial);
      for (const Group& g : groups(result, params)) row(d, g.section, g.key, summarize(select(result, d, g.keep)));
    }
    put("summary.csv", f);
  }
  {
    std::ostringstream f;
    f << "detector,frame,id,distance_m,side_px,perturbations,fully_visible,detected,wrong_id,corner_rms_px,"
         "corner_offset_px,translation_error_m,translation_error_pct,rotation_error_deg\n";
    for (const MarkerRecord& r : result.markers) {
      std::string p;
      for (const std::string& s : r.perturbations) p += (p.empty() ? "" : ";") + s;
      f << r.detector << "," << r.frame << "," << r.id << "," << r.distance_m << "," << r.side_px << "," << p << ","
        << r.fully_visible << "," << r.detected << "," << r.wrong_id << "," << r.corner_rms_px << ","
        << r.corner_offset_px << "," << r.translation_error_m << "," << r.translation_error_pct << "," << r.rotation_error_deg << "\n";
    }
    put("markers.csv", f);
  }
  {
    std::ostringstream f;
    f << "detector,frame,detect_ms,detections,has_truth,ids\n";
    for (const FrameRecord& r : result.frames) {
      std::string ids;
      for (int id : r.ids) ids += (ids.empty() ? "" : ";") + std::to_string(id);
      f << r.detector << "," << r.frame << "," << r.detect_ms << "," << r.detections << "," << r.has_truth << ","
        << ids << "\n";
    }
    put("frames.csv", f);
  }
  {
    std::ostringstream md, js;
    md << evaluationMarkdown(result, params);
    js << evaluationJson(result, params).dump(2) << "\n";
    put("report.md", md);
    put("report.json", js);
  }

  // Plot data: recall per distance band, and sorted errors (empirical CDFs) per detector.
  // Plotted: detectors that ran on frames with ground truth (a recording has none).
  std::vector<std::string> ran_detectors;
  for (const std::string& d : result.detectors)
    if (ran(result, d) && !select(result, d).empty()) ran_detectors.push_back(d);
  {
    std::ostringstream f;
    f << "# distance_m";
    for (const std::string& d : ran_detectors) f << " " << d;
    f << "\n";
    for (double lo : distanceBands(result, params.distance_band_m)) {
      f << lo + 0.5 * params.distance_band_m;
      for (const std::string& d : ran_detectors)
        f << " " << summarize(select(result, d, [&](const MarkerRecord& r) {
                     return r.distance_m >= lo && r.distance_m < lo + params.distance_band_m;
                   })).recall * 100.0;
      f << "\n";
    }
    put("recall_vs_distance.dat", f);
  }
  // A detector that found nothing has no error to plot (gnuplot refuses an empty data file).
  std::vector<std::string> corner_detectors, pose_detectors;
  for (const std::string& d : ran_detectors) {
    std::vector<double> c, t;
    for (const MarkerRecord* r : select(result, d)) {
      if (r->detected) c.push_back(r->corner_rms_px);
      if (r->has_pose) t.push_back(r->translation_error_pct);
    }
    std::sort(c.begin(), c.end());
    std::sort(t.begin(), t.end());
    std::ostringstream fc, ft;
    for (std::size_t k = 0; k < c.size(); ++k) fc << c[k] << " " << 100.0 * (k + 1) / c.size() << "\n";
    for (std::size_t k = 0; k < t.size(); ++k) ft << t[k] << " " << 100.0 * (k + 1) / t.size() << "\n";
    put("corner_error_" + d + ".dat", fc);
    put("pose_error_" + d + ".dat", ft);
    if (!c.empty()) corner_detectors.push_back(d);
    if (!t.empty()) pose_detectors.push_back(d);
  }
  {
    std::ostringstream g;
    g << "# gnuplot script written by airground dataset eval; run: gnuplot plots.gp\n";
    for (const char* term : {"pngcairo size 800,500", "svg size 800,500"}) {
      const std::string ext = std::string(term).rfind("png", 0) == 0 ? "png" : "svg";
      g << "set terminal " << term << "\nset key bottom left\nset grid\n";
      g << "set output 'recall_vs_distance." << ext << "'\nset title 'Recall vs distance'\n"
        << "set xlabel 'camera-to-marker distance (m)'\nset ylabel 'recall (%)'\nset yrange [0:105]\n";
      g << "plot ";
      for (std::size_t k = 0; k < ran_detectors.size(); ++k)
        g << (k ? ", " : "") << "'recall_vs_distance.dat' using 1:" << k + 2 << " with linespoints title '"
          << ran_detectors[k] << "'";
      if (ran_detectors.empty()) g << "0 notitle";
      g << "\nset yrange [0:100]\nset key bottom right\n";
      g << "set output 'corner_error." << ext << "'\nset title 'Corner RMS error (cumulative)'\n"
        << "set xlabel 'corner RMS error (px)'\nset ylabel 'detected markers (%)'\nset logscale x\nplot ";
      for (std::size_t k = 0; k < corner_detectors.size(); ++k)
        g << (k ? ", " : "") << "'corner_error_" << corner_detectors[k] << ".dat' using 1:2 with lines title '"
          << corner_detectors[k] << "'";
      if (corner_detectors.empty()) g << "[0.1:10] 1/0 title 'nothing detected'";
      g << "\nset output 'pose_error." << ext << "'\nset title 'Pose translation error (cumulative)'\n"
        << "set xlabel 'translation error (% of distance)'\nplot ";
      for (std::size_t k = 0; k < pose_detectors.size(); ++k)
        g << (k ? ", " : "") << "'pose_error_" << pose_detectors[k] << ".dat' using 1:2 with lines title '"
          << pose_detectors[k] << "'";
      if (pose_detectors.empty()) g << "[0.1:10] 1/0 title 'no pose estimated'";
      g << "\nunset logscale x\n";
    }
    put("plots.gp", g);
  }
  if (!write_error.empty()) return makeError(write_error);
  // Empty data files make gnuplot warn; its messages go to plots.log, its exit status judges.
  const auto plotted = runProgram({"gnuplot", {"plots.gp"}, dir, file("plots.log")});
  if (!plotted || *plotted != 0) {
    // gnuplot opens each output before it plots: what it left would look like a plot.
    for (const char* plot : {"recall_vs_distance", "corner_error", "pose_error"})
      for (const char* ext : {".png", ".svg"}) fs::remove(file(std::string(plot) + ext), ec);
    return makeError(file("plots.gp") + ": gnuplot failed (" +
                     (plotted ? "see plots.log" : plotted.error().message + "; is gnuplot installed?") +
                     "); CSV and Markdown are written");
  }
  return okStatus();
}

}  // namespace airground::datasets
