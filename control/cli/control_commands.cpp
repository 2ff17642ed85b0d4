#include "control_commands.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "airground/control/evaluation/coverage_flight.h"
#include "airground/control/evaluation/planner_episode.h"
#include "airground/control/evaluation/planner_scenes.h"
#include "airground/control/planners/dwa_planner.h"
#include "airground/control/planners/gd_dwa_planner.h"

namespace airground::control {
namespace {

using Json = nlohmann::ordered_json;

template <class T>
double quantile(std::vector<T> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t i = std::min(values.size() - 1, static_cast<std::size_t>(q * (values.size() - 1) + 0.5));
  return static_cast<double>(values[i]);
}

template <class T>
double mean(const std::vector<T>& values) {
  double sum = 0.0;
  for (const T& v : values) sum += static_cast<double>(v);
  return values.empty() ? 0.0 : sum / values.size();
}

// Everything `bench planners` reports for one planner.
struct PlannerTally {
  std::string name;
  int episodes = 0, successes = 0, collisions = 0;
  std::map<std::string, std::pair<int, int>> by_kind;  // kind → (successes, episodes)
  std::vector<double> times_to_goal, path_lengths, min_clearances;
  std::vector<std::size_t> evaluations;
  std::vector<double> cycle_seconds, cycle_cpu_seconds;

  void add(const PlannerScene& scene, const EpisodeResult& r) {
    ++episodes;
    auto& kind = by_kind[toString(scene.kind)];
    ++kind.second;
    if (r.success) {
      ++successes, ++kind.first;
      times_to_goal.push_back(r.time_to_goal);
      path_lengths.push_back(r.path_length);
    }
    if (r.collision) ++collisions;
    min_clearances.push_back(r.min_clearance);
    evaluations.insert(evaluations.end(), r.cycle_evaluations.begin(), r.cycle_evaluations.end());
    cycle_seconds.insert(cycle_seconds.end(), r.cycle_seconds.begin(), r.cycle_seconds.end());
    cycle_cpu_seconds.insert(cycle_cpu_seconds.end(), r.cycle_cpu_seconds.begin(), r.cycle_cpu_seconds.end());
  }

  Json toJson() const {
    Json j;
    j["planner"] = name;
    j["episodes"] = episodes;
    j["success_rate"] = episodes ? double(successes) / episodes : 0.0;
    j["collisions"] = collisions;
    for (const auto& [kind, counts] : by_kind)
      j["success_rate_by_kind"][kind] = counts.second ? double(counts.first) / counts.second : 0.0;
    j["time_to_goal_s"] = {{"median", quantile(times_to_goal, 0.5)}, {"p95", quantile(times_to_goal, 0.95)}};
    j["path_length_m"] = {{"median", quantile(path_lengths, 0.5)}, {"p95", quantile(path_lengths, 0.95)}};
    j["min_clearance_m"] = {{"min", quantile(min_clearances, 0.0)}, {"median", quantile(min_clearances, 0.5)}};
    j["evaluations_per_cycle"] = {{"mean", mean(evaluations)},
                                  {"median", quantile(evaluations, 0.5)},
                                  {"p95", quantile(evaluations, 0.95)}};
    j["time_per_cycle_us"] = {{"mean", 1e6 * mean(cycle_seconds)},
                              {"median", 1e6 * quantile(cycle_seconds, 0.5)},
                              {"p95", 1e6 * quantile(cycle_seconds, 0.95)}};
    j["cpu_time_per_cycle_us"] = {{"mean", 1e6 * mean(cycle_cpu_seconds)},
                                  {"median", 1e6 * quantile(cycle_cpu_seconds, 0.5)},
                                  {"p95", 1e6 * quantile(cycle_cpu_seconds, 0.95)}};
    j["cycles"] = evaluations.size();
    return j;
  }
};

void printPlannerTable(const std::vector<Json>& rows, const Json& ratio, int scenes, std::uint64_t seed) {
  std::printf("bench planners: %d scenes, seed %llu, closed loop, 360-beam LiDAR 0.12-3.5 m\n", scenes,
              static_cast<unsigned long long>(seed));
  std::printf("%-8s %8s %6s %10s %10s %10s %14s %16s %16s\n", "planner", "success", "coll.", "t_goal s",
              "path m", "min clr m", "evals med/p95", "wall us med/p95", "cpu us med/p95");
  for (const Json& r : rows) {
    char evals[32], times[32], cpu[32];
    std::snprintf(evals, sizeof evals, "%.0f/%.0f", r["evaluations_per_cycle"]["median"].get<double>(),
                  r["evaluations_per_cycle"]["p95"].get<double>());
    std::snprintf(times, sizeof times, "%.1f/%.1f", r["time_per_cycle_us"]["median"].get<double>(),
                  r["time_per_cycle_us"]["p95"].get<double>());
    std::snprintf(cpu, sizeof cpu, "%.1f/%.1f", r["cpu_time_per_cycle_us"]["median"].get<double>(),
                  r["cpu_time_per_cycle_us"]["p95"].get<double>());
    std::printf("%-8s %7.1f%% %6d %10.2f %10.2f %10.3f %14s %16s %16s\n", r["planner"].get<std::string>().c_str(),
                100.0 * r["success_rate"].get<double>(), r["collisions"].get<int>(),
                r["time_to_goal_s"]["median"].get<double>(), r["path_length_m"]["median"].get<double>(),
                r["min_clearance_m"]["min"].get<double>(), evals, times, cpu);
    std::printf("         by kind:");
    for (const auto& [kind, rate] : r["success_rate_by_kind"].items())
      std::printf(" %s %.1f%%", kind.c_str(), 100.0 * rate.get<double>());
    std::printf("\n");
  }
  std::printf("gd-dwa / dwa: evaluations per cycle x%.3f (mean), x%.3f (median); wall time per cycle x%.3f (median), "
              "x%.3f (mean); cpu time per cycle x%.3f (median), x%.3f (mean)\n",
              ratio["evaluations_mean"].get<double>(), ratio["evaluations_median"].get<double>(),
              ratio["time_median"].get<double>(), ratio["time_mean"].get<double>(),
              ratio["cpu_time_median"].get<double>(), ratio["cpu_time_mean"].get<double>());
}

int runBenchPlanners(int scenes, std::uint64_t seed, bool json) {
  auto dwa = DwaPlanner::create();
  auto gd = GdDwaPlanner::create();
  if (!dwa || !gd) {
    std::cerr << "bench planners: " << (!dwa ? dwa.error().message : gd.error().message) << "\n";
    return 1;
  }
  const std::vector<PlannerScene> field = generatePlannerScenes(scenes, seed);
  EpisodeParams episode;
  episode.time_cycles = true;
  std::vector<std::pair<const LocalPlanner*, PlannerTally>> tallies{{&*dwa, {}}, {&*gd, {}}};
  for (auto& [planner, tally] : tallies) {
    tally.name = planner->name();
    for (const PlannerScene& scene : field) tally.add(scene, runPlannerEpisode(*planner, scene, episode));
  }
  const Json a = tallies[0].second.toJson(), b = tallies[1].second.toJson();
  auto ratio = [&](const char* what, const char* stat) {
    const double den = a[what][stat].get<double>();
    return den > 0.0 ? b[what][stat].get<double>() / den : 0.0;
  };
  Json r;
  r["evaluations_mean"] = ratio("evaluations_per_cycle", "mean");
  r["evaluations_median"] = ratio("evaluations_per_cycle", "median");
  r["time_median"] = ratio("time_per_cycle_us", "median");
  r["time_mean"] = ratio("time_per_cycle_us", "mean");
  r["cpu_time_median"] = ratio("cpu_time_per_cycle_us", "median");
  r["cpu_time_mean"] = ratio("cpu_time_per_cycle_us", "mean");
  if (json) {
    Json out;
    out["schema"] = 1;
    out["bench"] = "planners";
    out["scenes"] = scenes;
    out["seed"] = seed;
    out["planners"] = {a, b};
    out["ratio_gd_dwa_over_dwa"] = r;
    std::cout << out.dump() << "\n";
  } else {
    printPlannerTable({a, b}, r, scenes, seed);
  }
  return 0;
}

int runBenchFlight(bool json) {
  CoverageFlightParams params;
  const auto begin = std::chrono::steady_clock::now();
  auto flight = flyCoverage(params);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (!flight) {
    std::cerr << "bench flight: " << flight.error().message << "\n";
    return 1;
  }
  GustParams gust_params;
  auto gust = flyGust(gust_params);
  if (!gust) {
    std::cerr << "bench flight: " << gust.error().message << "\n";
    return 1;
  }
  const double ratio = wall > 0.0 ? flight->simulated_seconds / wall : 0.0;
  if (json) {
    Json out;
    out["schema"] = 1;
    out["bench"] = "flight";
    out["area_m"] = {params.area.length_x, params.area.length_y};
    out["altitude_m"] = params.altitude;
    out["max_speed_m_s"] = params.limits.max_speed;
    out["max_acceleration_m_s2"] = params.limits.max_acceleration;
    out["control_rate_hz"] = params.control_rate;
    out["waypoints"] = flight->waypoints;
    out["rms_position_error_m"] = flight->rms_position_error;
    out["max_position_error_m"] = flight->max_position_error;
    out["max_altitude_error_m"] = flight->max_altitude_error;
    out["simulated_s"] = flight->simulated_seconds;
    out["wall_s"] = wall;
    out["simulated_over_wall"] = ratio;
    out["gust"] = {{"force_n", gust_params.force.norm()},
                   {"duration_s", gust_params.duration},
                   {"max_excursion_m", gust->max_excursion},
                   {"recovery_time_s", gust->recovery_time},
                   {"final_error_m", gust->final_error}};
    std::cout << out.dump() << "\n";
  } else {
    std::printf("bench flight: coverage of %.1f m x %.1f m at %.2f m, eps %.2f m/s, a %.2f m/s^2, %zu waypoints, %.0f Hz\n",
                params.area.length_x, params.area.length_y, params.altitude, params.limits.max_speed,
                params.limits.max_acceleration, flight->waypoints, params.control_rate);
    std::printf("  position error RMS %.2f cm, max %.2f cm; altitude error max %.2f cm\n",
                100 * flight->rms_position_error, 100 * flight->max_position_error, 100 * flight->max_altitude_error);
    std::printf("  simulated %.1f s in %.3f s wall: x%.0f real time\n", flight->simulated_seconds, wall, ratio);
    std::printf("  gust %.2f N for %.2f s: max excursion %.2f cm, back within %.0f cm after %.2f s, final error %.3f cm\n",
                gust_params.force.norm(), gust_params.duration, 100 * gust->max_excursion,
                100 * gust_params.recovered_within, gust->recovery_time, 100 * gust->final_error);
  }
  return 0;
}

}  // namespace

void addControlCommands(CLI::App& /*app*/, CLI::App& bench, int& exit_code) {
  CLI::App* planners = bench.add_subcommand("planners", "DWA vs GD-DWA, closed loop on random obstacle fields");
  auto scenes = std::make_shared<int>(500);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto planners_json = std::make_shared<bool>(false);
  planners->add_option("--scenes", *scenes, "number of random scenes")->check(CLI::Range(1, 1000000))->capture_default_str();
  planners->add_option("--seed", *seed, "seed of the scene generator")->capture_default_str();
  planners->add_flag("--json", *planners_json, "print one JSON object instead of a table");
  planners->callback([scenes, seed, planners_json, &exit_code] {
    exit_code = runBenchPlanners(*scenes, *seed, *planners_json);
  });

  CLI::App* flight = bench.add_subcommand("flight", "quadrotor coverage flight and gust recovery in simulation");
  auto flight_json = std::make_shared<bool>(false);
  flight->add_flag("--json", *flight_json, "print one JSON object instead of a table");
  flight->callback([flight_json, &exit_code] { exit_code = runBenchFlight(*flight_json); });
}

}  // namespace airground::control
