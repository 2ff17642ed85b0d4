#pragma once
// The real images of ViSP's test data (Debian package visp-images-data, which
// scripts/install-deps.sh installs), found the way ViSP's own tests find them: the
// VISP_INPUT_IMAGE_PATH environment variable, else the package's folder.

#include <string>

#include <visp3/core/vpIoTools.h>

namespace airground::test {

/// The path of relative (e.g. "AprilTag/benchmark/640x480") inside ViSP-images, or empty
/// when it is not there.
inline std::string vispImagesPath(const std::string& relative) {
  const std::string root = vpIoTools::getViSPImagesDataPath();
  if (root.empty()) return {};
  const std::string path = vpIoTools::createFilePath(root, relative);
  return vpIoTools::checkFilename(path) || vpIoTools::checkDirectory(path) ? path : std::string();
}

}  // namespace airground::test

/// The accuracy checks on real images are part of the suite: missing data fails the test
/// rather than skipping it silently.
#define AIRGROUND_REQUIRE_VISP_IMAGES(path)                                                           \
  if ((path).empty()) {                                                                              \
    FAIL() << "ViSP-images not found: install visp-images-data (scripts/install-deps.sh does) or set " \
              "VISP_INPUT_IMAGE_PATH";                                                               \
  }
