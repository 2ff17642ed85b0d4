#pragma once
// --record DIR: keeps every processed frame (PNG) and its JSON line for a later
// `airground dataset eval`. Writing PNGs is slower than detecting markers, so frames go to
// a writer thread through a bounded queue; a frame that finds it full is not recorded (its
// JSON line still is, with "recorded": false) and the drop is counted.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <visp3/core/vpImage.h>

#include "airground/core/result.h"

namespace airground::live {

struct FrameRecorderParams {
  /// Frames waiting for the writer thread before new ones are dropped.
  std::size_t max_queued_frames = 64;
};

class FrameRecorder {
public:
  /// Creates DIR (and DIR/images); refuses a DIR that already holds a recording.
  static Result<std::unique_ptr<FrameRecorder>> create(const std::string& dir,
                                                       const FrameRecorderParams& params = {});
  /// Writes what is queued, then closes the files.
  ~FrameRecorder();

  /// The image file of a frame, relative to DIR ("images/000042.png").
  static std::string imageName(std::int64_t frame);
  /// Queues a frame and its JSON line; returns false when the frame was dropped.
  bool record(std::int64_t frame, const vpImage<unsigned char>& image, const std::string& json_line);
  /// Waits until everything queued is on disk.
  void flush();

  std::uint64_t recorded() const;
  std::uint64_t dropped() const;
  /// The first write error, empty when none.
  std::string error() const;

private:
  FrameRecorder(std::string dir, FrameRecorderParams params);
  void write();

  struct Item {
    std::int64_t frame;
    vpImage<unsigned char> image;
    std::string line;
  };
  std::string dir_;
  FrameRecorderParams params_;
  std::ofstream jsonl_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> items_;
  bool busy_ = false;
  bool stopping_ = false;
  std::uint64_t recorded_ = 0;
  std::uint64_t dropped_ = 0;
  std::string error_;
  std::thread thread_;
};

}  // namespace airground::live
