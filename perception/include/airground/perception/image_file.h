#pragma once
// Reading an image file as the grey image the detectors take, with the one-line errors a
// user needs: missing, a folder or fifo, empty, not an image, too large, corrupt.
//
// The size is read from the file's header (stb_image's stbi_info, libtiff for TIFF) before
// anything is decoded, so that an image whose pixels would not fit in memory (a 30000×30000
// PNG of a few kilobytes) is refused by name instead of failing an allocation.

#include <cstdint>
#include <string>

#include <visp3/core/vpImage.h>

#include "airground/core/result.h"

namespace airground::perception {

/// Largest image file read: 512 MiB (an uncompressed 64-megapixel colour TIFF is 192 MiB).
inline constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{512} << 20;
/// Largest image decoded: 64 megapixels (2^26, e.g. 8192×8192), 64 MiB as 8-bit grey.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;

/// An image's size and format as its header gives them.
struct ImageHeader {
  std::string format;  ///< "PNG", "JPEG", "BMP", "PNM", "TIFF", …
  std::uint64_t width = 0, height = 0;
};

/// The header of path: its format and size, without decoding the pixels. Fails, naming the
/// path, for a file checkInputFile refuses, an empty file, a format whose size cannot be read
/// before decoding (PNG, JPEG, BMP, binary PGM/PPM, TIFF, GIF, TGA, PSD, HDR are read) or a
/// corrupt header.
Result<ImageHeader> readImageHeader(const std::string& path);

/// Ok when an image of width × height pixels is within max_pixels; else one line naming
/// `what` (a path or a field) and the limit.
Status checkImageSize(const std::string& what, std::uint64_t width, std::uint64_t height,
                      std::uint64_t max_pixels = kMaxImagePixels);

/// Reads path (its header first, see readImageHeader, and its size checked) as an 8-bit grey
/// image: a PNG with libpng, a JPEG with libjpeg, others with OpenCV. libpng's and libjpeg's
/// messages never reach stderr: an error is ours, one line naming the path. A JPEG on which
/// libjpeg warns (truncated or corrupt, which would decode as a half-grey picture) is refused
/// with libjpeg's warning; libpng's warnings are ignored, as OpenCV ignores them. With
/// quiet_decoder, fd 2 is muted while OpenCV decodes another format; leave it false in a
/// program whose other threads write to stderr meanwhile.
Result<vpImage<unsigned char>> readGreyImage(const std::string& path, bool quiet_decoder = true);

}  // namespace airground::perception
