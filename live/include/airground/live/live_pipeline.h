#pragma once
// The live pipeline: a capture thread reads the source (pacing a file at its nominal rate
// with realtime) and hands frames over through a FrameQueue of one or two frames; the
// calling thread processes them. From a camera (or a file played in real time), frames
// that arrive while the queue is full replace the oldest waiting one and are counted as
// dropped, so the pipeline never falls behind silently; a file read as fast as possible
// waits for room instead and loses nothing. A source that fails or stalls is reported and re-opened with exponential
// back-off; stop (set by a signal handler) ends the run after the frame in hand.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "airground/core/result.h"
#include "airground/live/frame_queue.h"
#include "airground/live/frame_source.h"
#include "airground/live/live_statistics.h"

namespace airground::live {

struct LivePipelineParams {
  /// Frames waiting between capture and processing: 1 (lowest latency) or 2.
  std::size_t queue_capacity = 1;
  /// Deliver a file's frames at its nominal rate, like a camera; otherwise as fast as read.
  bool realtime = false;
  /// Start a finite source again at its end (files and sequences only).
  bool loop = false;
  /// First wait before re-opening a failed source, seconds; doubled after each failure.
  double reopen_backoff_initial_s = 0.1;
  /// Longest wait between re-open attempts, seconds.
  double reopen_backoff_max_s = 5.0;
  /// Consecutive failed re-opens after which the run gives up; 0 never gives up.
  int max_reopen_attempts = 0;
  /// Seconds between two statistics lines; 0 prints none.
  double stats_period_s = 5.0;
  /// Stop after this many captured frames; 0 for no limit.
  std::int64_t max_frames = 0;
  /// Stop after this many seconds; 0 for no limit.
  double max_duration_s = 0.0;
};

class LivePipeline {
public:
  /// Processes one frame and writes its outputs; returns the latency from frame.captured
  /// to the moment its JSON line was written, in seconds, or an error that ends the run
  /// (e.g. frames that do not match the camera file). Called on run()'s thread.
  using FrameHandler = std::function<Result<double>(const Frame&)>;
  /// Receives one-line reports (failures, re-opens, statistics); called from both threads.
  using Log = std::function<void(const std::string&)>;

  LivePipeline(FrameSource& source, FrameHandler handler, Log log, LivePipelineParams params = {});

  /// Runs until the source ends (without loop), stop becomes true, a limit is reached, or
  /// the source cannot be re-opened any more. Fails when the first open() fails (bad
  /// input), when the handler fails, or after max_reopen_attempts; the frames processed
  /// until then still count.
  Status run(const std::atomic<bool>& stop);

  /// Text appended, after "; ", to each periodic statistics line (e.g. how the frames'
  /// body poses were found so far); called on run()'s thread.
  void setStatisticsNote(std::function<std::string()> note) { note_ = std::move(note); }

  LiveTotals totals() const { return stats_.totals(); }
  /// True once the source opened: there is a run to summarise.
  bool started() const { return started_; }

private:
  void capture(const std::atomic<bool>& stop);
  bool stopping(const std::atomic<bool>& stop) const { return stop || halt_; }
  bool reopen(const std::atomic<bool>& stop);
  bool sleepUnlessStopped(double seconds, const std::atomic<bool>& stop);

  FrameSource& source_;
  FrameHandler handler_;
  Log log_;
  std::function<std::string()> note_;
  LivePipelineParams params_;
  LiveStatistics stats_;
  FrameQueue queue_;
  bool started_ = false;
  std::atomic<bool> halt_{false};  ///< the handler failed: the capture thread stops too
  std::string capture_error_;      ///< written by the capture thread before it finishes
};

}  // namespace airground::live
