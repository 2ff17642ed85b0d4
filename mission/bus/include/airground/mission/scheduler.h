#pragma once
// Steps the nodes of the twin on one simulated clock. Each task runs at its own rate
// (dynamics ≥ 500 Hz, motion capture 100 Hz, camera 15 Hz, planners 10–20 Hz); tasks due
// at the same instant run in the order they were added; after each step the bus delivers
// what that step published, so the next task already sees it. Time is integer
// nanoseconds and tick k of a task is at llround(k·1e9/rate), so no period drifts and the
// run is the same on every call with the same inputs.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "airground/mission/bus.h"
#include "airground/mission/node.h"

namespace airground::mission {

class Scheduler {
public:
  /// `start`: the time the schedule begins at (a node process that joins a running
  /// mission starts at the clock it first sees; its tasks' first ticks are the ones ≥ start).
  explicit Scheduler(Bus& bus, TimeNs start = 0) : bus_(bus), now_(start) {}

  /// Adds a task; fails (returns false) on a rate that is not positive and finite.
  bool add(PeriodicTask task);
  /// Adds every task of a node, in the node's order.
  bool add(Node& node);

  /// Runs every task due at times ≤ end, in time order; between two instants it calls
  /// `stop()` and returns early when it answers true. Returns the time reached (the
  /// last instant stepped, or `end` if nothing was due after it).
  TimeNs runUntil(TimeNs end, const std::function<bool()>& stop = {});

  TimeNs now() const { return now_; }
  /// How many times each task has been stepped, in the order tasks were added.
  std::vector<std::uint64_t> stepCounts() const;
  std::vector<std::string> taskNames() const;
  /// A profile of the run: the seconds each task's steps took on the thread that runs the
  /// schedule (its CPU time, but for preemption), in the order tasks were added, then
  /// "bus/delivery", the messages delivered between steps (the subscribers' callbacks).
  std::vector<std::pair<std::string, double>> profile() const;

private:
  struct Entry {
    PeriodicTask task;
    std::uint64_t tick = 0;  ///< ticks done; the next is due at tickTime(tick)
    TimeNs due = 0;
    std::int64_t cpu_ns = 0;  ///< time in the task's steps
  };
  static TimeNs tickTime(std::uint64_t k, double rate_hz);

  Bus& bus_;
  std::vector<Entry> entries_;
  TimeNs now_ = 0;
  std::int64_t delivery_cpu_ns_ = 0;
};

}  // namespace airground::mission
