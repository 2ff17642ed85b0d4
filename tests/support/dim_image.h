#pragma once
// A dim or hazy scene made from a bright one: every grey level g → 128 + k·(g − 128), rounded
// (k = 0.1: a marker's black and white some 20 grey levels apart).

#include <cmath>

#include <visp3/core/vpImage.h>

namespace airground::test {

inline void scaleContrastAboutMidGrey(vpImage<unsigned char>& image, double k) {
  for (unsigned i = 0; i < image.getSize(); ++i)
    image.bitmap[i] = static_cast<unsigned char>(std::lround(128.0 + k * (image.bitmap[i] - 128.0)));
}

}  // namespace airground::test
