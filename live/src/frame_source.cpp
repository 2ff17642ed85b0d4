#include "airground/live/frame_source.h"

#include <cstring>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "airground/live/image_sequence_source.h"
#include "airground/live/v4l2_frame_source.h"
#include "airground/live/video_file_source.h"

namespace airground::live {

void toGreyImage(const cv::Mat& frame, vpImage<unsigned char>& grey) {
  cv::Mat g;
  if (frame.channels() == 3) cv::cvtColor(frame, g, cv::COLOR_BGR2GRAY);
  else if (frame.channels() == 4) cv::cvtColor(frame, g, cv::COLOR_BGRA2GRAY);
  else g = frame;
  grey.resize(static_cast<unsigned>(g.rows), static_cast<unsigned>(g.cols));
  for (int r = 0; r < g.rows; ++r) std::memcpy(grey[r], g.ptr<unsigned char>(r), static_cast<std::size_t>(g.cols));
}

Result<std::unique_ptr<FrameSource>> makeFrameSource(const std::string& source,
                                                     const FrameSourceParams& params) {
  namespace fs = std::filesystem;
  if (source.empty()) return makeError("argument --source: empty");
  std::error_code ec;
  if (source.rfind("/dev/video", 0) == 0) {
    if (!fs::exists(source, ec)) return makeError("source '" + source + "': no such device");
    return std::unique_ptr<FrameSource>(std::make_unique<V4l2FrameSource>(source, params));
  }
  if (fs::is_directory(source, ec) || source.find('%') != std::string::npos) {
    if (params.sequence_fps <= 0.0) return makeError("argument --fps: must be positive");
    return std::unique_ptr<FrameSource>(std::make_unique<ImageSequenceSource>(source, params.sequence_fps));
  }
  if (!fs::exists(source, ec)) return makeError("source '" + source + "': no such file");
  if (!fs::is_regular_file(source, ec)) return makeError("source '" + source + "': not a regular file");
  return std::unique_ptr<FrameSource>(std::make_unique<VideoFileSource>(source));
}

}  // namespace airground::live
