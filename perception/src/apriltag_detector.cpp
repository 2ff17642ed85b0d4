#include "airground/perception/apriltag_detector.h"

#include <algorithm>
#include <cctype>

namespace airground::perception {
namespace {

struct NamedFamily {
  const char* name;
  vpDetectorAprilTag::vpAprilTagFamily family;
};

constexpr NamedFamily kFamilies[] = {
    {"36h11", vpDetectorAprilTag::TAG_36h11},
    {"36h10", vpDetectorAprilTag::TAG_36h10},
    {"25h9", vpDetectorAprilTag::TAG_25h9},
    {"25h7", vpDetectorAprilTag::TAG_25h7},
    {"16h5", vpDetectorAprilTag::TAG_16h5},
    {"circle21h7", vpDetectorAprilTag::TAG_CIRCLE21h7},
#if defined(VISP_HAVE_APRILTAG_BIG_FAMILY)
    {"circle49h12", vpDetectorAprilTag::TAG_CIRCLE49h12},
    {"custom48h12", vpDetectorAprilTag::TAG_CUSTOM48h12},
    {"standard41h12", vpDetectorAprilTag::TAG_STANDARD41h12},
    {"standard52h13", vpDetectorAprilTag::TAG_STANDARD52h13},
#endif
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

Result<vpDetectorAprilTag::vpAprilTagFamily> aprilTagFamily(const std::string& name) {
  std::string key = lower(name);
  for (const char* prefix : {"tag_", "tag"}) {
    if (key.rfind(prefix, 0) == 0) {
      key = key.substr(std::string(prefix).size());
      break;
    }
  }
  for (const NamedFamily& f : kFamilies) {
    if (key == f.name) return f.family;
  }
  for (const char* big : {"circle49h12", "custom48h12", "standard41h12", "standard52h13"})
    if (key == big)
      return makeError("AprilTag family '" + name +
                       "' needs ViSP built with its big families (VISP_HAVE_APRILTAG_BIG_FAMILY); this ViSP "
                       "was built without them");
  return makeError("unknown AprilTag family '" + name +
                   "' (expected 36h11, 25h9, 16h5, circle21h7, 36h10 or 25h7)");
}

AprilTagMarkerDetector::AprilTagMarkerDetector(vpDetectorAprilTag::vpAprilTagFamily family,
                                               const AprilTagDetectorParams& params)
    : detector_(family), quad_decimate_(std::max(1.0f, params.quad_decimate)) {
  detector_.setAprilTagQuadDecimate(params.quad_decimate);
  detector_.setAprilTagQuadSigma(params.quad_sigma);
  detector_.setAprilTagNbThreads(params.threads);
}

Status AprilTagMarkerDetector::checkImage(unsigned width, unsigned height) const {
  if (const Status base = MarkerDetector::checkImage(width, height); !base) return base;
  // The library's quad detection runs on the image decimated by quad_decimate.
  const auto decimated = [this](unsigned n) { return static_cast<unsigned>(static_cast<float>(n) / quad_decimate_); };
  const unsigned min_side = kAprilTagMinSide, max_side = kAprilTagMaxSide;
  if (decimated(width) < min_side || decimated(height) < min_side || decimated(width) > max_side ||
      decimated(height) > max_side)
    return makeError("the AprilTag detector takes images of " + std::to_string(min_side) + " to " +
                     std::to_string(max_side) + " pixels a side" +
                     (quad_decimate_ > 1.0f ? " after decimation" : "") + " (this one is " +
                     std::to_string(width) + "x" + std::to_string(height) + ")");
  return okStatus();
}

std::vector<MarkerDetection> AprilTagMarkerDetector::detectMarkers(
    const vpImage<unsigned char>& I) {
  detector_.detect(I);
  const std::vector<int> ids = detector_.getTagsId();
  const std::vector<std::vector<vpImagePoint>> corners = detector_.getTagsCorners();
  std::vector<MarkerDetection> detections(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    detections[k].id = ids[k];
    // The AprilTag library gives BL, BR, TR, TL of the tag (its frame: x right, y up, ViSP's
    // default tag frame and ours); ours run TL, TR, BR, BL. It puts the centre of pixel
    // (0,0) at (0.5, 0.5), and ViSP passes its corners on as they are; ours is at (0,0)
    // (DESIGN.md): on this project's renders its corners were √0.5 px RMS from the truth,
    // (+0.5, +0.5) each, before this shift.
    for (size_t c = 0; c < 4; ++c) {
      const vpImagePoint& p = corners[k][3 - c];
      detections[k].corners[c] = vpImagePoint(p.get_i() - kAprilTagPixelCentre, p.get_j() - kAprilTagPixelCentre);
    }
  }
  return detections;
}

}  // namespace airground::perception
