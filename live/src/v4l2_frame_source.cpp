#include "airground/live/v4l2_frame_source.h"

#include <sys/stat.h>

#include <cstdlib>

namespace airground::live {

V4l2FrameSource::V4l2FrameSource(std::string device, const FrameSourceParams& params, SourceClocks clocks)
    : device_(std::move(device)), params_(params), clocks_(std::move(clocks)) {}

Status V4l2FrameSource::openCapture(cv::VideoCapture& capture) {
  struct stat st {};
  if (::stat(device_.c_str(), &st) != 0) return makeError("source '" + device_ + "': no such device");
  if (!S_ISCHR(st.st_mode)) return makeError("source '" + device_ + "': not a V4L2 character device");
  // OpenCV's V4L2 back-end gives up on a silent camera after this many seconds (default
  // 10); a shorter wait lets the pipeline report a stall and re-open sooner.
  ::setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", std::to_string(params_.device_stall_timeout_s).c_str(), 0);
  if (!capture.open(device_, cv::CAP_V4L2))
    return makeError("source '" + device_ + "': cannot open the V4L2 device (busy, or not a capture device)");
  return okStatus();
}

Status V4l2FrameSource::open() {
  capture_.release();
  Status opened = openCapture(capture_);
  if (!opened) return opened;
  if (params_.device_width > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, params_.device_width);
  if (params_.device_height > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, params_.device_height);
  fps_ = capture_.get(cv::CAP_PROP_FPS);
  offset_ = measureClockOffset(clocks_);
  return okStatus();
}

Result<std::optional<SourceFrame>> V4l2FrameSource::read() {
  if (!capture_.isOpened()) return makeError("source '" + device_ + "': not open");
  if (!capture_.read(bgr_) || bgr_.empty())
    return makeError("source '" + device_ + "': no frame (camera disconnected or stalled)");
  // The v4l2_buffer time stamp of the frame just dequeued (OpenCV's cap_v4l.cpp keeps it
  // from VIDIOC_DQBUF), not the dequeue time, which comes up to 4 queued frames later.
  const FrameStamp stamp = frameStampFromDriver(capture_.get(cv::CAP_PROP_POS_MSEC), clocks_.unix_s(), offset_,
                                                params_.device_max_stamp_age_s);
  ++(stamp.origin == FrameStampOrigin::kDriver ? driver_stamps_ : dequeue_stamps_);
  SourceFrame frame;
  frame.stamp_s = stamp.unix_s;
  frame.age_s = stamp.age_s;
  toGreyImage(bgr_, frame.image);
  return std::optional<SourceFrame>(std::move(frame));
}

std::string V4l2FrameSource::describeStamps() const {
  return "frame stamps: " + std::to_string(driver_stamps_) + " from the driver's buffers (latency from the frame's time), " +
         std::to_string(dequeue_stamps_) + " at dequeue (latency from dequeue)";
}

Status V4l2FrameSource::rewind() {
  return makeError("source '" + device_ + "': a camera cannot be rewound (--loop is for files)");
}

void V4l2FrameSource::close() { capture_.release(); }

}  // namespace airground::live
