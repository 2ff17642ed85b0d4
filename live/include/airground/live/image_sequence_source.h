#pragma once
// An image sequence: every image of a folder in name order, or the files a printf pattern
// (img_%04d.png) names, counting up from the first index that exists (0 or 1).

#include <cstddef>
#include <string>
#include <vector>

#include "airground/live/frame_source.h"

namespace airground::live {

class ImageSequenceSource : public FrameSource {
public:
  ImageSequenceSource(std::string folder_or_pattern, double fps);

  /// Fails when the folder holds no image or the pattern names no file.
  Status open() override;
  Result<std::optional<SourceFrame>> read() override;
  Status rewind() override;
  void close() override {}
  double nominalFps() const override { return fps_; }
  bool isLive() const override { return false; }
  std::string name() const override { return spec_; }

private:
  std::string spec_;
  double fps_;
  std::vector<std::string> files_;  ///< a folder's images, sorted; empty for a pattern
  bool is_pattern_ = false;
  int first_index_ = 0;
  std::size_t next_ = 0;
};

}  // namespace airground::live
