#pragma once
// A video file (anything FFmpeg decodes) through cv::VideoCapture.

#include <cstdint>
#include <string>

#include <opencv2/videoio.hpp>

#include "airground/live/frame_source.h"

namespace airground::live {

class VideoFileSource : public FrameSource {
public:
  explicit VideoFileSource(std::string path);

  /// Fails with a message naming the file when it is not a video FFmpeg can decode.
  Status open() override;
  Result<std::optional<SourceFrame>> read() override;
  Status rewind() override;
  void close() override;
  double nominalFps() const override { return fps_; }
  bool isLive() const override { return false; }
  std::string name() const override { return path_; }

private:
  std::string path_;
  cv::VideoCapture capture_;
  cv::Mat bgr_;
  double fps_ = 0.0;
  /// Index of the next frame to deliver; a re-open after an error resumes there.
  std::int64_t next_frame_ = 0;
};

}  // namespace airground::live
