#include "airground/live/frame_source.h"

#include <filesystem>

#include "airground/live/image_sequence_source.h"
#include "airground/live/v4l2_frame_source.h"
#include "airground/live/video_file_source.h"

namespace airground::live {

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
