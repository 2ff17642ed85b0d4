#include "airground/perception/image_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

namespace airground::perception {
namespace {

/// Sends fd 2 to /dev/null for its lifetime.
class MutedStderr {
public:
  MutedStderr() : saved_(::dup(STDERR_FILENO)) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
  ~MutedStderr() {
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  MutedStderr(const MutedStderr&) = delete;
  MutedStderr& operator=(const MutedStderr&) = delete;

private:
  int saved_;
};

cv::Mat decodeGrey(const std::string& path) {
  try {
    return cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    return cv::Mat();
  }
}

}  // namespace

Result<vpImage<unsigned char>> readGreyImage(const std::string& path, bool quiet_decoder) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return makeError(path + ": cannot open image (missing or unreadable)");
  if (in.tellg() == 0) return makeError(path + ": empty image file");
  in.close();
  cv::Mat mat;
  if (quiet_decoder) {
    const MutedStderr mute;
    mat = decodeGrey(path);
  } else {
    mat = decodeGrey(path);
  }
  if (mat.empty()) return makeError(path + ": not a readable image (corrupt or unknown format)");
  vpImage<unsigned char> I(static_cast<unsigned>(mat.rows), static_cast<unsigned>(mat.cols));
  for (int r = 0; r < mat.rows; ++r) std::copy(mat.ptr<unsigned char>(r), mat.ptr<unsigned char>(r) + mat.cols, I[r]);
  return I;
}

}  // namespace airground::perception
