#include "airground/live/v4l2_frame_source.h"

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>


namespace airground::live {

V4l2FrameSource::V4l2FrameSource(std::string device, const FrameSourceParams& params)
    : device_(std::move(device)), params_(params) {}

Status V4l2FrameSource::open() {
  struct stat st {};
  if (::stat(device_.c_str(), &st) != 0) return makeError("source '" + device_ + "': no such device");
  if (!S_ISCHR(st.st_mode)) return makeError("source '" + device_ + "': not a V4L2 character device");
  // OpenCV's V4L2 back-end gives up on a silent camera after this many seconds (default
  // 10); a shorter wait lets the pipeline report a stall and re-open sooner.
  ::setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", std::to_string(params_.device_stall_timeout_s).c_str(), 0);
  capture_.release();
  if (!capture_.open(device_, cv::CAP_V4L2))
    return makeError("source '" + device_ + "': cannot open the V4L2 device (busy, or not a capture device)");
  if (params_.device_width > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, params_.device_width);
  if (params_.device_height > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, params_.device_height);
  fps_ = capture_.get(cv::CAP_PROP_FPS);
  return okStatus();
}

Result<std::optional<SourceFrame>> V4l2FrameSource::read() {
  if (!capture_.isOpened()) return makeError("source '" + device_ + "': not open");
  if (!capture_.read(bgr_) || bgr_.empty())
    return makeError("source '" + device_ + "': no frame (camera disconnected or stalled)");
  SourceFrame frame;
  frame.stamp_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  toGreyImage(bgr_, frame.image);
  return std::optional<SourceFrame>(std::move(frame));
}

Status V4l2FrameSource::rewind() {
  return makeError("source '" + device_ + "': a camera cannot be rewound (--loop is for files)");
}

void V4l2FrameSource::close() { capture_.release(); }

}  // namespace airground::live
