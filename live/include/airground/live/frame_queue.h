#pragma once
// The hand-over between the capture thread and the processing thread: a queue of at most
// one or two frames. When detection is slower than the camera the oldest waiting frame is
// dropped (the freshest one is what a robot needs) and the drop is counted by the caller.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

#include <visp3/core/vpImage.h>

namespace airground::live {

/// A frame as the pipeline carries it.
struct Frame {
  std::int64_t index = 0;  ///< 0-based over the run, counting dropped frames and re-opens
  double stamp_s = 0.0;    ///< the source's time stamp (SourceFrame::stamp_s)
  /// The origin of the latency: the frame's stamp for a camera whose driver stamps its
  /// buffers (SourceFrame::age_s before it left the source), else when it left the source
  /// (after real-time pacing).
  std::chrono::steady_clock::time_point captured;
  double captured_unix_s = 0.0;  ///< the same instant (the latency origin) as UNIX time
  vpImage<unsigned char> image;
};

class FrameQueue {
public:
  explicit FrameQueue(std::size_t capacity);

  /// Adds a frame; returns true when the oldest waiting frame was dropped to make room.
  bool push(Frame frame);
  /// Adds a frame once there is room (a file read as fast as possible loses nothing);
  /// gives up, returning false, when stop() becomes true while waiting.
  template <class StopPredicate>
  bool pushWhenRoom(Frame frame, StopPredicate stop);
  /// Waits up to timeout for a frame; std::nullopt on time-out or once closed and empty.
  std::optional<Frame> pop(std::chrono::milliseconds timeout);
  /// No more frames will come; pop() still hands out what waits.
  void close();
  /// True once closed and empty.
  bool drained() const;

private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable room_;
  std::deque<Frame> frames_;
  bool closed_ = false;
};

template <class StopPredicate>
bool FrameQueue::pushWhenRoom(Frame frame, StopPredicate stop) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    while (frames_.size() >= capacity_) {
      if (stop()) return false;
      room_.wait_for(lock, std::chrono::milliseconds(20));
    }
    frames_.push_back(std::move(frame));
  }
  ready_.notify_one();
  return true;
}

}  // namespace airground::live
