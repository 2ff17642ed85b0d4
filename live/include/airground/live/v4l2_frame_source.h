#pragma once
// A V4L2 camera (/dev/videoN) through OpenCV's V4L2 back-end.

#include <string>

#include <opencv2/videoio.hpp>

#include "airground/live/frame_source.h"

namespace airground::live {

class V4l2FrameSource : public FrameSource {
public:
  V4l2FrameSource(std::string device, const FrameSourceParams& params);

  Status open() override;
  Result<std::optional<SourceFrame>> read() override;
  Status rewind() override;
  void close() override;
  double nominalFps() const override { return fps_; }
  bool isLive() const override { return true; }
  std::string name() const override { return device_; }

private:
  std::string device_;
  FrameSourceParams params_;
  cv::VideoCapture capture_;
  cv::Mat bgr_;
  double fps_ = 0.0;
};

}  // namespace airground::live
