#include "airground/live/frame_recorder.h"

#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>

namespace airground::live {
namespace fs = std::filesystem;

Result<std::unique_ptr<FrameRecorder>> FrameRecorder::create(const std::string& dir,
                                                             const FrameRecorderParams& params) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / "detections.jsonl", ec))
    return makeError("argument --record: '" + dir + "' already holds a recording");
  fs::create_directories(fs::path(dir) / "images", ec);
  if (ec) return makeError("argument --record: cannot create '" + dir + "': " + ec.message());
  std::unique_ptr<FrameRecorder> r(new FrameRecorder(dir, params));
  if (!r->jsonl_) return makeError("argument --record: cannot write '" + dir + "/detections.jsonl'");
  return r;
}

FrameRecorder::FrameRecorder(std::string dir, FrameRecorderParams params)
    : dir_(std::move(dir)), params_(params), jsonl_(fs::path(dir_) / "detections.jsonl") {
  thread_ = std::thread([this] { write(); });
}

FrameRecorder::~FrameRecorder() {
  flush();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

std::string FrameRecorder::imageName(std::int64_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "images/%06lld.png", static_cast<long long>(frame));
  return name;
}

bool FrameRecorder::record(std::int64_t frame, const vpImage<unsigned char>& image, const std::string& line) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (items_.size() >= params_.max_queued_frames) {
      ++dropped_;
      return false;
    }
    items_.push_back(Item{frame, image, line});
  }
  changed_.notify_all();
  return true;
}

void FrameRecorder::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return items_.empty() && !busy_; });
}

std::uint64_t FrameRecorder::recorded() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return recorded_;
}

std::uint64_t FrameRecorder::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::string FrameRecorder::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void FrameRecorder::write() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv::Mat grey;
  while (true) {
    changed_.wait(lock, [this] { return stopping_ || !items_.empty(); });
    if (items_.empty()) return;  // stopping, and nothing left
    Item item = std::move(items_.front());
    items_.pop_front();
    busy_ = true;
    lock.unlock();
    vpImageConvert::convert(item.image, grey);
    const std::string path = (fs::path(dir_) / imageName(item.frame)).string();
    bool ok = cv::imwrite(path, grey);
    jsonl_ << item.line << '\n';
    jsonl_.flush();
    ok = ok && static_cast<bool>(jsonl_);
    lock.lock();
    busy_ = false;
    if (ok) ++recorded_;
    else if (error_.empty()) error_ = "--record: cannot write '" + path + "'";
    changed_.notify_all();
  }
}

}  // namespace airground::live
