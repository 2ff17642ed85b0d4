#pragma once
// Counts of a live run, updated from the capture and processing threads: frames in, frames
// processed, frames dropped, source failures and re-opens, latency from capture to output.
// A window (reset at each report) gives the periodic line on stderr; the totals give the
// final summary.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "airground/live/latency_histogram.h"

namespace airground::live {

struct LiveWindow {
  double seconds = 0.0;
  double fps_in = 0.0;
  double fps_processed = 0.0;
  std::uint64_t dropped = 0;
  double latency_median_ms = 0.0;
  double latency_p99_ms = 0.0;
};

struct LiveTotals {
  double seconds = 0.0;
  std::uint64_t captured = 0;
  std::uint64_t processed = 0;
  std::uint64_t dropped = 0;
  std::uint64_t source_failures = 0;  ///< read errors and stalls reported
  std::uint64_t reopens = 0;          ///< successful re-opens after a failure
  double latency_median_ms = 0.0;
  double latency_p99_ms = 0.0;
  double latency_max_ms = 0.0;
};

class LiveStatistics {
public:
  using Clock = std::chrono::steady_clock;
  explicit LiveStatistics(Clock::time_point start = Clock::now());

  void countCaptured();
  void countDropped();
  void countProcessed(double latency_s);
  void countSourceFailure();
  void countReopen();

  /// The window since the last call (or the start), then starts a new one.
  LiveWindow takeWindow(Clock::time_point now = Clock::now());
  LiveTotals totals(Clock::time_point now = Clock::now()) const;

private:
  mutable std::mutex mutex_;
  Clock::time_point start_;
  Clock::time_point window_start_;
  LiveTotals totals_;
  LatencyHistogram latency_;
  std::uint64_t window_captured_ = 0;
  std::uint64_t window_dropped_ = 0;
  std::vector<double> window_latency_s_;
};

/// "live: 30.0 fps in, 30.0 fps processed, 0 dropped, latency median 1.2 ms p99 3.4 ms"
std::string describe(const LiveWindow& w);
/// The final summary, one line.
std::string describe(const LiveTotals& t);

}  // namespace airground::live
