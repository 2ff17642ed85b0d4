#include "airground/live/live_pipeline.h"

#include <algorithm>
#include <exception>
#include <thread>

namespace airground::live {

using Clock = std::chrono::steady_clock;

LivePipeline::LivePipeline(FrameSource& source, FrameHandler handler, Log log, LivePipelineParams params)
    : source_(source),
      handler_(std::move(handler)),
      log_(std::move(log)),
      params_(params),
      queue_(std::clamp<std::size_t>(params.queue_capacity, 1, 2)) {}

bool LivePipeline::sleepUnlessStopped(double seconds, const std::atomic<bool>& stop) {
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < until) {
    if (stopping(stop)) return false;
    std::this_thread::sleep_for(std::min<Clock::duration>(until - Clock::now(), std::chrono::milliseconds(20)));
  }
  return !stopping(stop);
}

bool LivePipeline::reopen(const std::atomic<bool>& stop) {
  double wait_s = params_.reopen_backoff_initial_s;
  for (int attempt = 1; params_.max_reopen_attempts == 0 || attempt <= params_.max_reopen_attempts; ++attempt) {
    log_("live: re-opening '" + source_.name() + "' in " + std::to_string(wait_s) + " s (attempt " +
         std::to_string(attempt) + ")");
    if (!sleepUnlessStopped(wait_s, stop)) return false;
    source_.close();
    Status opened = source_.open();
    if (opened) {
      stats_.countReopen();
      log_("live: source '" + source_.name() + "' re-opened");
      return true;
    }
    log_("live: " + opened.error().message);
    wait_s = std::min(2.0 * wait_s, params_.reopen_backoff_max_s);
  }
  capture_error_ = "source '" + source_.name() + "': gave up after " +
                   std::to_string(params_.max_reopen_attempts) + " failed re-opens";
  return false;
}

void LivePipeline::capture(const std::atomic<bool>& stop) {
  const bool paced = params_.realtime && !source_.isLive() && source_.nominalFps() > 0.0;
  // A camera (or a file played like one) does not wait for detection: frames that find
  // the queue full are dropped. A file read as fast as possible waits instead.
  const bool drops = source_.isLive() || paced;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(paced ? 1.0 / source_.nominalFps() : 0.0));
  auto next_release = Clock::now();
  bool schedule_started = false;
  std::int64_t index = 0;
  const auto start = Clock::now();
  while (!stopping(stop)) {
    if (params_.max_frames > 0 && index >= params_.max_frames) break;
    if (params_.max_duration_s > 0.0 &&
        std::chrono::duration<double>(Clock::now() - start).count() >= params_.max_duration_s) break;
    Result<std::optional<SourceFrame>> read = source_.read();
    if (!read) {
      stats_.countSourceFailure();
      log_("live: " + read.error().message);
      if (!reopen(stop)) break;
      schedule_started = false;
      continue;
    }
    if (!read->has_value()) {  // end of a finite source
      if (!params_.loop) break;
      Status rewound = source_.rewind();
      if (!rewound) {
        capture_error_ = rewound.error().message;
        break;
      }
      continue;
    }
    if (paced) {
      // A camera's clock: frame n is due at start + n·period. When reading fell behind so
      // far that frame n + 1 is already due, a camera would have overwritten frame n: it
      // counts as captured and dropped, and the newest due frame is delivered instead.
      if (!schedule_started) {  // the clock starts with the first frame, not with open()
        next_release = Clock::now();
        schedule_started = true;
      }
      const auto due = next_release;
      next_release += period;
      if (Clock::now() >= next_release) {
        ++index;
        stats_.countCaptured();
        stats_.countDropped();
        continue;
      }
      while (!stopping(stop) && Clock::now() < due)
        std::this_thread::sleep_for(std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(20)));
      if (stopping(stop)) break;
    }
    Frame frame;
    frame.index = index++;
    frame.stamp_s = (*read)->stamp_s;
    frame.image = std::move((*read)->image);
    // The latency counts from the frame's stamp: for a camera with driver stamps, the
    // frame's time in the driver, age_s before read() returned it; else now.
    frame.captured = Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>((*read)->age_s));
    frame.captured_unix_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() - (*read)->age_s;
    stats_.countCaptured();
    if (drops) {
      if (queue_.push(std::move(frame))) stats_.countDropped();
    } else if (!queue_.pushWhenRoom(std::move(frame), [&] { return stopping(stop); })) {
      stats_.countDropped();  // stopped while waiting: this frame is not processed
    }
  }
  queue_.close();
}

Status LivePipeline::run(const std::atomic<bool>& stop) {
  Status opened = source_.open();
  if (!opened) return opened;
  started_ = true;

  std::thread capture_thread([&] { capture(stop); });
  std::string handler_error;

  auto next_report = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(params_.stats_period_s));
  while (!queue_.drained()) {
    std::optional<Frame> frame = queue_.pop(std::chrono::milliseconds(100));
    if (frame) {
      try {
        Result<double> latency_s = handler_error.empty() ? handler_(*frame) : Result<double>(0.0);
        if (!latency_s) {
          handler_error = latency_s.error().message;
          halt_ = true;
        } else if (handler_error.empty()) {
          stats_.countProcessed(*latency_s);
        }
      } catch (const std::exception& e) {  // a library throwing on one odd frame must not end the run
        log_("live: frame " + std::to_string(frame->index) + ": " + e.what());
      }
    }
    if (params_.stats_period_s > 0.0 && Clock::now() >= next_report) {
      log_(describe(stats_.takeWindow()) + (note_ ? "; " + note_() : std::string()));
      next_report += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.stats_period_s));
    }
    // On stop the capture thread closes the queue; the frames already waiting are still
    // processed, so every frame counted in is accounted for in the summary.
  }
  capture_thread.join();
  if (!handler_error.empty()) return makeError(handler_error);
  if (!capture_error_.empty()) return makeError(capture_error_);
  return okStatus();
}

}  // namespace airground::live
