#pragma once
// `airground bench allocation`: the paper's greedy Algorithm 1 against the optimal
// (Hungarian) assignment. Part 1 compares total distance on random instances; part 2
// times one allocation with Google Benchmark on square instances up to max_size².

#include <cstdint>

namespace airground::mission {

struct AllocationBenchOptions {
  std::uint64_t seed = 1;
  int instances = 1000;     ///< random instances for the distance comparison
  int min_robots = 2, max_robots = 50;
  int min_targets = 2, max_targets = 200;
  double area_side_m = 10.0;  ///< robots and targets uniform in a square of this side
  int max_size = 1000;        ///< largest n = m timed
  bool json = false;          ///< print JSON instead of tables
};

/// Runs the bench and prints its results; returns the process exit code.
int runAllocationBench(const AllocationBenchOptions& options);

}  // namespace airground::mission
