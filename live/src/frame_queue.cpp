#include "airground/live/frame_queue.h"

#include <algorithm>

namespace airground::live {

FrameQueue::FrameQueue(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

bool FrameQueue::push(Frame frame) {
  bool dropped = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frames_.size() >= capacity_) {
      frames_.pop_front();
      dropped = true;
    }
    frames_.push_back(std::move(frame));
  }
  ready_.notify_one();
  return dropped;
}

std::optional<Frame> FrameQueue::pop(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [this] { return !frames_.empty() || closed_; })) return std::nullopt;
  if (frames_.empty()) return std::nullopt;
  Frame frame = std::move(frames_.front());
  frames_.pop_front();
  room_.notify_one();
  return frame;
}

void FrameQueue::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

bool FrameQueue::drained() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_ && frames_.empty();
}

}  // namespace airground::live
