#include "airground/mission/mission_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

namespace airground::mission {
namespace {

double rmsTracking(const MissionRecord& record, Phase phase) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& s : record.uav)
    if (s.phase == phase) sum += (s.position - s.desired).squaredNorm(), ++n;
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

// Rounded so that the JSON text does not depend on the last bits of a double's printing.
double rounded(double v, double unit) { return std::round(v / unit) * unit; }

}  // namespace

RunInfo runInfo(const World& world, const std::string& world_name, const std::string& planner,
                const std::string& allocator) {
  RunInfo run;
  run.world = world_name;
  run.planner = planner;
  run.allocator = allocator;
  run.detector = world.mission.detector;
  run.seed = world.seed;
  return run;
}

void endRun(RunInfo& run, MissionOutcome outcome, std::string reason) {
  run.outcome = outcome;
  run.end_reason = std::move(reason);
  run.finished = outcome == MissionOutcome::kAllTargetsReached;
}

MissionSummary summarizeMission(const MissionRecord& record, const World& world, const RunInfo& run) {
  MissionSummary s;
  s.run = run;
  std::map<int, const Target*> estimates;
  for (const auto& t : record.targets.targets) estimates[t.marker_id] = &t;
  std::map<int, const ReachedEvent*> reached;
  for (const auto& e : record.task_ends)
    if (e.outcome == TaskOutcome::kReached && !reached.count(e.target_id)) reached[e.target_id] = &e;

  double error_sum = 0.0;
  for (std::size_t i = 0; i < world.markers.size(); ++i) {
    const MarkerSpec& m = world.markers[i];
    TargetScore score;
    score.id = m.id;
    score.truth = markerPlacement(world, i).centre;  // the marker's centre, tilted or flat
    score.objects_in_margin = m.strokes > 0;
    if (auto it = estimates.find(m.id); it != estimates.end()) {
      score.detected = true;
      score.estimate = {it->second->position.x, it->second->position.y, it->second->position.z};
      score.error_mm = 1000.0 * (score.estimate - score.truth).norm();
      score.observations = it->second->observation_count;
      ++s.markers_detected;
      error_sum += score.error_mm;
      s.max_error_mm = std::max(s.max_error_mm, score.error_mm);
    }
    if (auto it = reached.find(m.id); it != reached.end()) {
      score.reached = true;
      score.reached_by = it->second->robot;
      score.reached_at_s = toSeconds(it->second->stamp_ns);
      ++s.targets_reached;
    }
    s.targets.push_back(score);
  }
  for (const auto& [id, target] : estimates)
    if (std::none_of(world.markers.begin(), world.markers.end(), [id = id](const MarkerSpec& m) { return m.id == id; }))
      s.false_targets.push_back(id);
  s.mean_error_mm = s.markers_detected ? error_sum / s.markers_detected : 0.0;
  for (const bool objects : {false, true}) {
    MarginGroup g;
    g.objects_in_margin = objects;
    for (const TargetScore& t : s.targets) {
      if (t.objects_in_margin != objects) continue;
      ++g.total;
      if (t.detected) ++g.detected, g.mean_error_mm += t.error_mm;
    }
    if (g.detected) g.mean_error_mm /= g.detected;
    if (g.total) s.table_i.push_back(g);
  }

  for (std::size_t i = 0; i < record.phases.size(); ++i) {
    const double start = toSeconds(record.phases[i].stamp_ns);
    const double end = i + 1 < record.phases.size() ? toSeconds(record.phases[i + 1].stamp_ns) : run.simulated_s;
    if (record.phases[i].phase != Phase::kDone)
      s.phase_durations_s.emplace_back(phaseName(record.phases[i].phase), end - start);
  }
  s.coverage_rms_m = rmsTracking(record, Phase::kCoverage);
  s.reaching_rms_m = rmsTracking(record, Phase::kReaching);
  s.distance_travelled_m = record.distance_travelled;
  s.collisions = record.collisions;
  std::set<std::uint32_t> rounds;
  for (const auto& a : record.assignments) rounds.insert(a.round);
  s.allocation_rounds = static_cast<int>(rounds.size());
  s.success = run.finished && s.collisions.empty() && s.false_targets.empty() &&
              s.markers_detected == static_cast<int>(world.markers.size()) &&
              s.targets_reached == static_cast<int>(world.markers.size());
  return s;
}

std::string summaryJson(const MissionSummary& s, const MissionRecord& record) {
  using nlohmann::ordered_json;
  auto mm = [](double v) { return rounded(v, 0.01); };
  auto m = [](double v) { return rounded(v, 1e-5); };
  auto xyz = [&](const Eigen::Vector3d& p) { return ordered_json::array({m(p.x()), m(p.y()), m(p.z())}); };

  ordered_json j;
  j["format"] = "airground-mission-summary";
  j["version"] = 1;
  j["world"] = s.run.world;
  j["seed"] = s.run.seed;
  j["planner"] = s.run.planner;
  j["allocator"] = s.run.allocator;
  j["detector"] = s.run.detector;
  j["bus"] = s.run.bus;
  if (s.run.bus != "in-process") j["rate"] = s.run.rate;
  j["success"] = s.success;
  j["outcome"] = missionOutcomeName(s.run.outcome);
  j["end_reason"] = s.run.end_reason;
  j["markers"] = {{"detected", s.markers_detected}, {"total", s.targets.size()},
                  {"reached", s.targets_reached}, {"false_detections", s.false_targets}};
  j["estimate_error_mm"] = {{"mean", mm(s.mean_error_mm)}, {"max", mm(s.max_error_mm)}};
  ordered_json table_i = ordered_json::array();
  for (const MarginGroup& g : s.table_i)
    table_i.push_back({{"objects_in_margin", g.objects_in_margin}, {"detected", g.detected}, {"total", g.total},
                       {"mean_error_mm", mm(g.mean_error_mm)}});
  j["table_i"] = table_i;
  ordered_json targets = ordered_json::array();
  for (const auto& t : s.targets) {
    ordered_json o{{"id", t.id}, {"truth", xyz(t.truth)}, {"objects_in_margin", t.objects_in_margin},
                   {"detected", t.detected}};
    if (t.detected) {
      o["estimate"] = xyz(t.estimate);
      o["error_mm"] = mm(t.error_mm);
      o["observations"] = t.observations;
    }
    o["reached"] = t.reached;
    if (t.reached) o["reached_by"] = t.reached_by, o["reached_at_s"] = m(t.reached_at_s);
    targets.push_back(o);
  }
  j["targets"] = targets;
  ordered_json phases = ordered_json::object();
  for (const auto& [name, d] : s.phase_durations_s) phases[name] = m(d);
  j["phase_durations_s"] = phases;
  j["uav_tracking_rms_m"] = {{"coverage", m(s.coverage_rms_m)}, {"reaching", m(s.reaching_rms_m)}};
  ordered_json distances = ordered_json::object();
  for (const auto& [robot, d] : s.distance_travelled_m) distances[robot] = m(d);
  j["distance_travelled_m"] = distances;
  ordered_json collisions = ordered_json::array();
  for (const auto& c : s.collisions) collisions.push_back({{"t", m(c.t)}, {"robot", c.robot}, {"with", c.with}});
  j["collisions"] = {{"count", s.collisions.size()}, {"events", collisions}};
  ordered_json rounds = ordered_json::array();
  for (const auto& a : record.assignments)
    rounds.push_back({{"t", m(toSeconds(a.stamp_ns))}, {"round", a.round}, {"robot", a.robot}, {"target", a.target_id},
                      {"park", a.park}});
  j["allocation"] = {{"rounds", s.allocation_rounds}, {"assignments", rounds}};
  j["simulated_s"] = m(s.run.simulated_s);
  // The only part that changes from run to run with the same inputs.
  j["timing"] = {{"wall_s", rounded(s.run.wall_s, 1e-3)},
                 {"simulated_over_wall", s.run.wall_s > 0 ? rounded(s.run.simulated_s / s.run.wall_s, 0.01) : 0.0},
                 {"cpu_s", rounded(s.run.cpu_s, 1e-3)},
                 {"simulated_over_cpu", s.run.cpu_s > 0 ? rounded(s.run.simulated_s / s.run.cpu_s, 0.01) : 0.0}};
  if (!s.run.task_seconds.empty()) {
    ordered_json tasks = ordered_json::object();
    for (const auto& [name, seconds] : s.run.task_seconds) tasks[name] = rounded(seconds, 1e-4);
    j["timing"]["task_seconds"] = tasks;
  }
  return j.dump(2) + "\n";
}

void printMissionSummary(const MissionSummary& s, const std::string& out) {
  std::printf("mission: %s (%s)\n", s.success ? "success" : "FAILED", s.run.end_reason.c_str());
  std::printf("  markers detected  %d/%zu, mean estimate error %.1f mm (max %.1f)\n", s.markers_detected,
              s.targets.size(), s.mean_error_mm, s.max_error_mm);
  for (const auto& t : s.targets)
    std::printf("    marker %2d  %s  error %6.1f mm  %3u observations  %s\n", t.id, t.detected ? "found  " : "MISSED ",
                t.error_mm, t.observations, t.reached ? ("reached by " + t.reached_by).c_str() : "not reached");
  std::printf("  targets reached   %d, collisions %zu, allocation rounds %d\n", s.targets_reached, s.collisions.size(),
              s.allocation_rounds);
  std::printf("  UAV tracking RMS  %.1f mm along the coverage, %.1f mm while reaching\n", 1000 * s.coverage_rms_m,
              1000 * s.reaching_rms_m);
  std::printf("  phases           ");
  for (const auto& [name, d] : s.phase_durations_s) std::printf(" %s %.1f s", name.c_str(), d);
  std::printf("\n  time              %.1f s simulated in %.1f s wall (%.1fx real time)\n", s.run.simulated_s,
              s.run.wall_s, s.run.wall_s > 0 ? s.run.simulated_s / s.run.wall_s : 0.0);
  if (!out.empty()) std::printf("  written to        %s/ (summary.json, report.html)\n", out.c_str());
}

}  // namespace airground::mission
