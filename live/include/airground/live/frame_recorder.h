#pragma once
// --record DIR: keeps every processed frame and its JSON line as an airground dataset
// without ground truth (docs/datasets.md): DIR/dataset.yaml (camera, dictionary, marker
// side, `ground_truth: none`), DIR/images/NNNNNN.png named by frame index, and
// DIR/detections.jsonl (the lines live printed). `airground dataset eval DIR` runs the
// detectors on it again. Writing PNGs is slower than detecting markers, so frames go to a
// writer thread through a bounded queue; a frame that finds it full keeps its JSON line but
// not its image, and the drop is counted.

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
#include "airground/datasets/dataset.h"

namespace airground::live {

struct FrameRecorderParams {
  /// Frames waiting for the writer thread before new ones are dropped.
  std::size_t max_queued_frames = 64;
};

class FrameRecorder {
public:
  /// Creates DIR (and DIR/images) and writes DIR/dataset.yaml from info (its ground truth
  /// is set to none); refuses a DIR that already holds a recording or a dataset.
  static Result<std::unique_ptr<FrameRecorder>> create(const std::string& dir, datasets::DatasetInfo info,
                                                       const FrameRecorderParams& params = {});
  /// Writes what is queued, then finish().
  ~FrameRecorder();

  /// The image file of a frame, relative to DIR ("images/000042.png").
  static std::string imageName(std::int64_t frame);
  /// Queues a frame and its JSON line; returns false when the frame was dropped.
  bool record(std::int64_t frame, const vpImage<unsigned char>& image, const std::string& json_line);
  /// Waits until everything queued is on disk.
  void flush();
  /// flush(), then writes the frame count into dataset.yaml. Fails on the first write error.
  Status finish();

  std::uint64_t recorded() const;
  std::uint64_t dropped() const;
  /// The first write error, empty when none.
  std::string error() const;

private:
  FrameRecorder(std::string dir, datasets::DatasetInfo info, FrameRecorderParams params);
  void write();

  struct Item {
    std::int64_t frame;
    vpImage<unsigned char> image;  ///< empty: dropped, the line only
    std::string line;
  };
  std::string dir_;
  datasets::DatasetInfo info_;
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
