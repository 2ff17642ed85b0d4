#include "airground/live/video_file_source.h"

#include <cstdlib>


namespace airground::live {

VideoFileSource::VideoFileSource(std::string path) : path_(std::move(path)) {}

Status VideoFileSource::open() {
  capture_.release();
  // FFmpeg logs its errors ("moov atom not found") on stderr; our error is the one line.
  // OpenCV reads this variable when it first opens a file with FFmpeg (a user's value wins).
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET
  // FFmpeg only: OpenCV's image-sequence back-end would take a lone picture for a video.
  if (!capture_.open(path_, cv::CAP_FFMPEG))
    return makeError("source '" + path_ + "': not a video file FFmpeg can decode");
  fps_ = capture_.get(cv::CAP_PROP_FPS);
  if (next_frame_ > 0) capture_.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(next_frame_));
  return okStatus();
}

Result<std::optional<SourceFrame>> VideoFileSource::read() {
  if (!capture_.isOpened()) return makeError("source '" + path_ + "': not open");
  if (!capture_.read(bgr_) || bgr_.empty()) return std::optional<SourceFrame>();  // end of file
  SourceFrame frame;
  frame.stamp_s = fps_ > 0.0 ? static_cast<double>(next_frame_) / fps_
                             : capture_.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
  ++next_frame_;
  toGreyImage(bgr_, frame.image);
  return std::optional<SourceFrame>(std::move(frame));
}

Status VideoFileSource::rewind() {
  next_frame_ = 0;
  if (capture_.isOpened() && capture_.set(cv::CAP_PROP_POS_FRAMES, 0.0)) return okStatus();
  return open();
}

void VideoFileSource::close() { capture_.release(); }

}  // namespace airground::live
