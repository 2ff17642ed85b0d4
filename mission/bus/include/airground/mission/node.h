#pragma once
// A node of the mission (sim, uav, coordinator, ugv, gcs). It is built on a `Bus&`,
// subscribes in its constructor, and does its work in periodic tasks the scheduler (or,
// on a robot, the process's own loop) calls at the task's rate with the current time.
// Callbacks from the bus and task steps never run concurrently.

#include <functional>
#include <string>
#include <vector>

#include "airground/mission/messages.h"

namespace airground::mission {

/// One thing a node does at a fixed rate: `step(now)` is called at times k / rate_hz,
/// k = 0, 1, 2, ... (rounded to the nanosecond).
struct PeriodicTask {
  std::string name;  ///< "<node>/<what>", e.g. "sim/dynamics", for logs and profiles
  double rate_hz = 0.0;
  std::function<void(TimeNs now)> step;
};

class Node {
public:
  virtual ~Node() = default;
  virtual std::string name() const = 0;
  /// The node's periodic work; the node must outlive whoever runs the tasks.
  virtual std::vector<PeriodicTask> tasks() = 0;
};

}  // namespace airground::mission
