#pragma once
// A V4L2 camera (/dev/videoN) through OpenCV's V4L2 back-end. Each frame is stamped with
// the driver's buffer time stamp (CLOCK_MONOTONIC, converted to UNIX time by the offset
// between the clocks measured at open: frame_stamp.h), or with its dequeue time when the
// back-end gives no usable stamp; describeStamps() counts which.

#include <cstdint>
#include <string>

#include <opencv2/videoio.hpp>

#include "airground/live/frame_source.h"
#include "airground/live/frame_stamp.h"

namespace airground::live {

class V4l2FrameSource : public FrameSource {
public:
  V4l2FrameSource(std::string device, const FrameSourceParams& params,
                  SourceClocks clocks = SourceClocks::system());

  Status open() override;
  Result<std::optional<SourceFrame>> read() override;
  Status rewind() override;
  void close() override;
  double nominalFps() const override { return fps_; }
  bool isLive() const override { return true; }
  std::string name() const override { return device_; }
  /// "frame stamps: 1795 from the driver's buffers (latency from exposure), 5 at dequeue"
  std::string describeStamps() const override;
  std::uint64_t driverStamps() const { return driver_stamps_; }
  std::uint64_t dequeueStamps() const { return dequeue_stamps_; }

protected:
  /// Opens the device in capture with OpenCV's V4L2 back-end. A test puts another
  /// back-end behind the source (a video file has no V4L2 buffer stamps).
  virtual Status openCapture(cv::VideoCapture& capture);

private:
  std::string device_;
  FrameSourceParams params_;
  SourceClocks clocks_;
  ClockOffset offset_;
  cv::VideoCapture capture_;
  cv::Mat bgr_;
  double fps_ = 0.0;
  std::uint64_t driver_stamps_ = 0;
  std::uint64_t dequeue_stamps_ = 0;
};

}  // namespace airground::live
