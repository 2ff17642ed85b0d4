#include "airground/live/image_sequence_source.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "airground/perception/image_file.h"

namespace airground::live {
namespace fs = std::filesystem;

namespace {

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".ppm" ||
         ext == ".bmp" || ext == ".tif" || ext == ".tiff";
}

/// A pattern with exactly one integer conversion (%d, %04d) and no other '%'.
bool isSafePattern(const std::string& s) {
  static const std::regex one_conversion(R"(^[^%]*%0?[0-9]*d[^%]*$)");
  return std::regex_match(s, one_conversion);
}

std::string patternPath(const std::string& pattern, int index) {
  std::array<char, 4096> buf{};
  std::snprintf(buf.data(), buf.size(), pattern.c_str(), index);  // checked by isSafePattern
  return buf.data();
}

}  // namespace

ImageSequenceSource::ImageSequenceSource(std::string folder_or_pattern, double fps)
    : spec_(std::move(folder_or_pattern)), fps_(fps) {}

Status ImageSequenceSource::open() {
  std::error_code ec;
  if (fs::is_directory(spec_, ec)) {
    if (files_.empty()) {
      for (const auto& entry : fs::directory_iterator(spec_, ec))
        if (entry.is_regular_file() && isImageFile(entry.path())) files_.push_back(entry.path().string());
      std::sort(files_.begin(), files_.end());
    }
    if (files_.empty()) return makeError("source '" + spec_ + "': folder holds no image");
    return okStatus();
  }
  if (!isSafePattern(spec_))
    return makeError("source '" + spec_ + "': an image pattern needs exactly one %d conversion");
  is_pattern_ = true;
  if (fs::exists(patternPath(spec_, 0), ec)) first_index_ = 0;
  else if (fs::exists(patternPath(spec_, 1), ec)) first_index_ = 1;
  else return makeError("source '" + spec_ + "': no file '" + patternPath(spec_, 0) + "' or '" + patternPath(spec_, 1) + "'");
  return okStatus();
}

Result<std::optional<SourceFrame>> ImageSequenceSource::read() {
  std::string path;
  if (is_pattern_) {
    path = patternPath(spec_, first_index_ + static_cast<int>(next_));
    std::error_code ec;
    if (!fs::exists(path, ec)) return std::optional<SourceFrame>();
  } else {
    if (next_ >= files_.size()) return std::optional<SourceFrame>();
    path = files_[next_];
  }
  // Not muted: the statistics thread may be writing to stderr meanwhile.
  Result<vpImage<unsigned char>> grey = perception::readGreyImage(path, /*quiet_decoder=*/false);
  if (!grey) {
    ++next_;  // a re-open goes on with the next image
    return makeError("source '" + spec_ + "': " + grey.error().message);
  }
  SourceFrame frame;
  frame.stamp_s = fps_ > 0.0 ? static_cast<double>(next_) / fps_ : 0.0;
  ++next_;
  frame.image = std::move(*grey);
  return std::optional<SourceFrame>(std::move(frame));
}

Status ImageSequenceSource::rewind() {
  next_ = 0;
  return okStatus();
}

}  // namespace airground::live
