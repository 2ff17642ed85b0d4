#pragma once
// Reading an image file as the grey image the detectors take, with the one-line errors a
// user needs: missing or unreadable, empty, not a decodable image.

#include <string>

#include <visp3/core/vpImage.h>

#include "airground/core/result.h"

namespace airground::perception {

/// Reads path (any format OpenCV decodes) as an 8-bit grey image. With quiet_decoder, fd 2
/// is muted while the file is decoded, because libpng prints its own diagnostics ("libpng
/// error: Read Error") for a corrupt PNG and our error is the one line; leave it false in a
/// program whose other threads write to stderr meanwhile.
Result<vpImage<unsigned char>> readGreyImage(const std::string& path, bool quiet_decoder = true);

}  // namespace airground::perception
