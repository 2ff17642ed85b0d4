#pragma once
// A study: the mission over a range of seeded random worlds (`bench mission`), possibly cut
// into shards run on many hosts (`--shard K/N`, e.g. a Slurm job array) and merged after
// (`bench merge`). The study's JSON holds one entry per world, so the merge of every shard
// gives the same table as one run over the same seeds: the worlds are listed by seed, and
// only the timing differs.

#include <cstdint>
#include <string>
#include <vector>

#include "airground/core/result.h"

namespace airground::mission {

/// One world of a study and how its mission ended.
struct WorldRun {
  std::uint64_t seed = 0;
  bool success = false;
  std::string reason;  ///< the end reason; on failure with what was detected and reached
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< the run's CPU time; 0 over DDS (each node process has its own)
};

/// Shard `index` of `count` (1-based, as Slurm's array indices and GNU parallel's {%}).
struct Shard {
  int index = 1;
  int count = 1;
};

/// "K/N" with 1 ≤ K ≤ N; the error names the argument.
Result<Shard> parseShard(const std::string& text, const std::string& argument = "--shard");

/// The K-th of N contiguous slices of the study's `worlds` worlds, as offsets [begin, end)
/// from the first seed; the slices cover every world once and differ in size by one at most.
std::pair<int, int> shardRange(int worlds, const Shard& shard);

struct Study {
  // What the study is: two shards merge only when all of these agree.
  int worlds = 0;  ///< worlds of the whole study (every shard)
  std::uint64_t first_seed = 1;
  std::string planner, allocator, detector, bus;
  Shard shard;  ///< {1, 1}: the whole study
  // What it found, in seed order.
  std::vector<WorldRun> runs;
  // Timing (differs from run to run).
  int jobs = 1;
  double wall_s = 0.0;  ///< elapsed wall time of this run of the study (the parts' sum once merged)

  int succeeded() const;
  double successRate() const;  ///< over the worlds run
  double simulatedSeconds() const;
  double cpuSeconds() const;
};

/// The study as `bench mission --json` prints it.
std::string studyJson(const Study& study);

/// A study read back from its JSON; `source` (a file name) is what errors name.
Result<Study> parseStudyJson(const std::string& text, const std::string& source);

/// Merges the shards of one study into the study as one run would give it. Fails, naming
/// the file, when a part belongs to another study (seeds, planner, allocator, detector, bus
/// or shard count), when two parts are the same shard, or when a shard is missing (with
/// the seeds it holds). `sources` names the parts in errors.
Result<Study> mergeStudies(const std::vector<Study>& parts, const std::vector<std::string>& sources);

/// The table `bench mission` prints at the end: the success rate, the seeds, the options,
/// the time, and every failure with its seed and reason.
void printStudy(const Study& study);

}  // namespace airground::mission
