#include "allocation_bench.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "airground/mission/greedy_allocator.h"
#include "airground/mission/hungarian_allocator.h"

namespace airground::mission {
namespace {

std::vector<Eigen::Vector2d> randomPoints(int count, double side, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coord(0.0, side);
  std::vector<Eigen::Vector2d> points(static_cast<std::size_t>(count));
  for (auto& p : points) p = {coord(rng), coord(rng)};
  return points;
}

struct RatioStats {
  int instances = 0;
  double mean = 0.0;
  double worst = 1.0;
  int worst_robots = 0, worst_targets = 0;
  int greedy_optimal = 0;  ///< instances where greedy's total equals the optimum
};

RatioStats compareTotals(const AllocationBenchOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<int> robots(o.min_robots, o.max_robots);
  std::uniform_int_distribution<int> targets(o.min_targets, o.max_targets);
  const GreedyAllocator greedy;
  const HungarianAllocator optimal;
  RatioStats s;
  double sum = 0.0;
  for (int k = 0; k < o.instances; ++k) {
    const int n = robots(rng);
    const int m = targets(rng);
    const Eigen::MatrixXd d = distanceMatrix(randomPoints(n, o.area_side_m, rng), randomPoints(m, o.area_side_m, rng));
    const double best = totalDistance(d, optimal.allocate(d));
    const double ratio = best > 0.0 ? totalDistance(d, greedy.allocate(d)) / best : 1.0;
    sum += ratio;
    if (ratio <= 1.0 + 1e-12) ++s.greedy_optimal;
    if (ratio > s.worst) s.worst = ratio, s.worst_robots = n, s.worst_targets = m;
    ++s.instances;
  }
  s.mean = s.instances > 0 ? sum / s.instances : 1.0;
  return s;
}

void timeAllocation(benchmark::State& state, const TaskAllocator& allocator, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int n = static_cast<int>(state.range(0));
  const int m = static_cast<int>(state.range(1));
  const Eigen::MatrixXd d = distanceMatrix(randomPoints(n, 10.0, rng), randomPoints(m, 10.0, rng));
  for (auto _ : state) benchmark::DoNotOptimize(allocator.allocate(d));
  state.counters["robots"] = n;
  state.counters["targets"] = m;
}

}  // namespace

int runAllocationBench(const AllocationBenchOptions& o) {
  if (o.min_robots < 1 || o.max_robots < o.min_robots || o.min_targets < 1 || o.max_targets < o.min_targets) {
    std::fprintf(stderr, "bench allocation: robot and target ranges must be 1 ≤ min ≤ max\n");
    return 2;
  }
  const RatioStats s = compareTotals(o);
  nlohmann::json j;  // with --json, printed once the timings are in it: one JSON value on stdout
  if (o.json) {
    j = {{"bench", "allocation"}, {"seed", o.seed}, {"instances", s.instances},
         {"robots", {o.min_robots, o.max_robots}}, {"targets", {o.min_targets, o.max_targets}},
         {"greedy_over_optimal_total_distance", {{"mean", s.mean}, {"worst", s.worst},
           {"worst_instance", {{"robots", s.worst_robots}, {"targets", s.worst_targets}}}}},
         {"greedy_optimal_fraction", s.instances ? double(s.greedy_optimal) / s.instances : 0.0}};
  } else {
    std::printf("Total distance, greedy (Algorithm 1) / optimal (Hungarian), %d random instances\n"
                "(%d-%d robots x %d-%d targets in a %.0f m square, seed %llu):\n"
                "  mean %.4f   worst %.4f (%d robots x %d targets)   greedy optimal in %d/%d\n\n",
                s.instances, o.min_robots, o.max_robots, o.min_targets, o.max_targets, o.area_side_m,
                static_cast<unsigned long long>(o.seed), s.mean, s.worst, s.worst_robots, s.worst_targets,
                s.greedy_optimal, s.instances);
  }
  std::fflush(stdout);

  const GreedyAllocator greedy;
  const HungarianAllocator optimal;
  std::vector<std::pair<int, int>> sizes = {{2, 2}, {10, 10}, {50, 200}};
  for (int side = 100; side <= o.max_size; side *= 10) sizes.push_back({side, side});
  if (std::find(sizes.begin(), sizes.end(), std::make_pair(o.max_size, o.max_size)) == sizes.end())
    sizes.push_back({o.max_size, o.max_size});
  for (const TaskAllocator* a : {static_cast<const TaskAllocator*>(&greedy), static_cast<const TaskAllocator*>(&optimal)}) {
    auto* b = benchmark::RegisterBenchmark(("allocation/" + a->name()).c_str(),
                                           [a, &o](benchmark::State& st) { timeAllocation(st, *a, o.seed); });
    for (const auto& [n, m] : sizes) b->Args({n, m});
    b->Unit(benchmark::kMicrosecond);
  }
  std::vector<char*> argv = {const_cast<char*>("airground")};
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (o.json) {
    // Google Benchmark's own JSON (context and one entry per timing) as the "timings" field.
    std::ostringstream timings;
    benchmark::JSONReporter reporter;
    reporter.SetOutputStream(&timings);
    reporter.SetErrorStream(&std::cerr);
    benchmark::RunSpecifiedBenchmarks(&reporter);
    j["timings"] = nlohmann::json::parse(timings.str(), nullptr, false);
    std::printf("%s\n", j.dump().c_str());
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}

}  // namespace airground::mission
