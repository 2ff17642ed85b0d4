// Compares the JSON lines of `airground live` with the ground truth the acceptance video
// was written with (truth.jsonl of airground_live_test_video), frame by frame:
//   recall    — fully visible markers of the processed frames detected with their id,
//   precision — detections that are a marker in view with that id,
//   corner error — distance of each detected corner to its true position (pixels),
//   position error — |ITM − true ITM| (metres) of detections that carry an iTm.
// A detection counts as a match when its corners' RMS error is below --max-corner-px.
//
// usage: airground_live_match truth.jsonl live.jsonl [--max-corner-px 3]

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "airground/live/latency_histogram.h"

int main(int argc, char** argv) {
  CLI::App app{"Matches airground live's JSON lines against the ground truth of the test video"};
  std::string truth_path, live_path;
  double max_corner_px = 3.0;
  app.add_option("TRUTH", truth_path, "truth.jsonl")->required()->check(CLI::ExistingFile);
  app.add_option("LIVE", live_path, "the JSON lines of airground live")->required()->check(CLI::ExistingFile);
  app.add_option("--max-corner-px", max_corner_px, "RMS corner error of a match, pixels")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::map<std::int64_t, nlohmann::json> truth;
  {
    std::ifstream in(truth_path);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      try {
        nlohmann::json j = nlohmann::json::parse(line);
        const auto frame = j.at("frame").get<std::int64_t>();
        truth[frame] = std::move(j);
      } catch (const nlohmann::json::exception& e) {
        std::fprintf(stderr, "airground_live_match: %s:%d: %s\n", truth_path.c_str(), n, e.what());
        return 1;
      }
    }
  }
  if (truth.empty()) {
    std::fprintf(stderr, "airground_live_match: %s: no frames\n", truth_path.c_str());
    return 1;
  }
  std::size_t frames = 0, visible = 0, found = 0, detections = 0, correct = 0, with_position = 0;
  std::vector<double> corner_err, position_err;
  // One line of live against the truth of its frame; throws nlohmann::json::exception on a
  // field that is missing or of the wrong type (reported with the line number below).
  auto match = [&](const nlohmann::json& j) {
    // A looped video counts frames on; the truth repeats with the video.
    const std::int64_t frame = j.at("frame").get<std::int64_t>() % static_cast<std::int64_t>(truth.size());
    const auto t = truth.find(frame);
    if (t == truth.end()) return;
    ++frames;
    std::map<int, const nlohmann::json*> in_view, fully;
    for (const auto& m : t->second.at("markers")) {
      in_view[m.at("id").get<int>()] = &m;
      if (m.at("fully_visible").get<bool>()) fully[m.at("id").get<int>()] = &m;
    }
    visible += fully.size();
    for (const auto& d : j.at("detections")) {
      ++detections;
      const int id = d.at("id").get<int>();
      const auto m = in_view.find(id);
      if (m == in_view.end()) continue;
      double sum_sq = 0.0;
      std::vector<double> errs;
      for (int c = 0; c < 4; ++c) {
        const double du = d.at("corners").at(c).at(0).get<double>() - m->second->at("corners").at(c).at(0).get<double>();
        const double dv = d.at("corners").at(c).at(1).get<double>() - m->second->at("corners").at(c).at(1).get<double>();
        errs.push_back(std::hypot(du, dv));
        sum_sq += du * du + dv * dv;
      }
      if (std::sqrt(sum_sq / 4.0) > max_corner_px) continue;
      ++correct;
      if (fully.count(id)) ++found;
      corner_err.insert(corner_err.end(), errs.begin(), errs.end());
      if (d.contains("iTm")) {
        ++with_position;
        double sq = 0.0;
        for (int a = 0; a < 3; ++a) {
          const double e = d.at("iTm").at("t").at(a).get<double>() - m->second->at("iTm").at("t").at(a).get<double>();
          sq += e * e;
        }
        position_err.push_back(std::sqrt(sq));
      }
    }
  };
  std::ifstream in(live_path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    try {
      match(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& e) {
      std::fprintf(stderr, "airground_live_match: %s:%d: %s\n", live_path.c_str(), n, e.what());
      return 1;
    }
  }
  using airground::live::sampleQuantile;
  const double recall = visible ? static_cast<double>(found) / static_cast<double>(visible) : 0.0;
  const double precision = detections ? static_cast<double>(correct) / static_cast<double>(detections) : 0.0;
  nlohmann::json report = {
      {"frames", frames},
      {"fully_visible_markers", visible},
      {"found", found},
      {"recall", recall},
      {"detections", detections},
      {"correct", correct},
      {"precision", precision},
      {"corner_error_px", {{"median", sampleQuantile(corner_err, 0.5)}, {"p95", sampleQuantile(corner_err, 0.95)}}},
      {"position_error_m",
       {{"count", with_position}, {"median", sampleQuantile(position_err, 0.5)}, {"p95", sampleQuantile(position_err, 0.95)}}}};
  std::printf("%s\n", report.dump(2).c_str());
  return 0;
}
