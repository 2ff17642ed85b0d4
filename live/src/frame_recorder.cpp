#include "airground/live/frame_recorder.h"

#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>

#include "airground/datasets/dataset_format.h"

namespace airground::live {
namespace fs = std::filesystem;

Result<std::unique_ptr<FrameRecorder>> FrameRecorder::create(const std::string& dir, datasets::DatasetInfo info,
                                                             const FrameRecorderParams& params) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / "detections.jsonl", ec) || fs::exists(fs::path(dir) / datasets::kDatasetYaml, ec))
    return makeError("argument --record: '" + dir + "' already holds a recording or a dataset");
  fs::create_directories(fs::path(dir) / datasets::kImagesFolder, ec);
  if (ec) return makeError("argument --record: cannot create '" + dir + "': " + ec.message());
  info.has_ground_truth = false;
  const Status yaml = datasets::writeDatasetYaml((fs::path(dir) / datasets::kDatasetYaml).string(), info, 0);
  if (!yaml) return makeError("argument --record: " + yaml.error().message);
  std::unique_ptr<FrameRecorder> r(new FrameRecorder(dir, std::move(info), params));
  if (!r->jsonl_) return makeError("argument --record: cannot write '" + dir + "/detections.jsonl'");
  return r;
}

FrameRecorder::FrameRecorder(std::string dir, datasets::DatasetInfo info, FrameRecorderParams params)
    : dir_(std::move(dir)), info_(std::move(info)), params_(params), jsonl_(fs::path(dir_) / "detections.jsonl") {
  thread_ = std::thread([this] { write(); });
}

Status FrameRecorder::finish() {
  flush();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error_.empty()) return makeError(error_);
  const Status yaml = datasets::writeDatasetYaml((fs::path(dir_) / datasets::kDatasetYaml).string(), info_, recorded_);
  if (!yaml) error_ = "--record: " + yaml.error().message;
  return yaml;
}

FrameRecorder::~FrameRecorder() {
  (void)finish();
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
      items_.push_back(Item{frame, vpImage<unsigned char>(), line});  // the line is kept
      changed_.notify_all();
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
    const bool with_image = item.image.getSize() > 0;
    const std::string path = (fs::path(dir_) / imageName(item.frame)).string();
    bool ok = true;
    if (with_image) {
      vpImageConvert::convert(item.image, grey);
      try {
        ok = cv::imwrite(path, grey);
      } catch (const cv::Exception&) {
        ok = false;
      }
    }
    jsonl_ << item.line << '\n';
    jsonl_.flush();
    const bool line_ok = static_cast<bool>(jsonl_);
    lock.lock();
    busy_ = false;
    if (ok && line_ok && with_image) ++recorded_;
    if (!ok && error_.empty()) error_ = "--record: cannot write '" + path + "'";
    if (!line_ok && error_.empty()) error_ = "--record: cannot write '" + dir_ + "/detections.jsonl'";
    changed_.notify_all();
  }
}

}  // namespace airground::live
