#pragma once
// AprilTag markers through ViSP's vpDetectorAprilTag, as a MarkerDetector: the same
// detections (ids, corners in our TL, TR, BR, BL order, poses) as the ArUco detectors.

#include <string>

#include <visp3/detection/vpDetectorAprilTag.h>

#include "airground/core/result.h"
#include "airground/perception/marker_detector.h"

namespace airground::perception {

/// The family called `name`: "36h11", "tag36h11" or "TAG_36h11" (case-insensitive), and so
/// for 25h9, 16h5, circle21h7, 36h10, 25h7 (and the big families when ViSP has them).
Result<vpDetectorAprilTag::vpAprilTagFamily> aprilTagFamily(const std::string& name);

/// Where the AprilTag library (and ViSP's AprilTag ground truth) puts the centre of pixel
/// (0,0): at (0.5, 0.5). AprilTagMarkerDetector converts its corners to this project's
/// convention (centre at (0,0)) by subtracting it; so must a reader of ViSP's truth files.
inline constexpr double kAprilTagPixelCentre = 0.5;

/// The sides, in pixels, of the quad-detection image the AprilTag library takes without
/// crashing (checked by AprilTagMarkerDetector::checkImage).
inline constexpr unsigned kAprilTagMinSide = 3;
inline constexpr unsigned kAprilTagMaxSide = 32767;

struct AprilTagDetectorParams {
  /// Quad detection on an image decimated by this factor (1: full resolution, ViSP's
  /// default, best corners).
  float quad_decimate = 1.0f;
  /// Gaussian blur σ (px) applied before quad detection (0: none, ViSP's default).
  float quad_sigma = 0.0f;
  /// Threads of the AprilTag library (1: deterministic timing, single-thread benchmarks).
  int threads = 1;
};

class AprilTagMarkerDetector : public MarkerDetector {
public:
  explicit AprilTagMarkerDetector(vpDetectorAprilTag::vpAprilTagFamily family,
                                  const AprilTagDetectorParams& params = {});

  /// The AprilTag library (ViSP 3.5's copy) crashes on an image whose quad-detection
  /// image (the image decimated by quad_decimate) is 2 px or less in height (SIGSEGV) or
  /// 32768 px or more in width (an assertion aborts): such images are refused.
  Status checkImage(unsigned width, unsigned height) const override;

protected:
  std::vector<MarkerDetection> detectMarkers(const vpImage<unsigned char>& I) override;

private:
  vpDetectorAprilTag detector_;
  float quad_decimate_;
};

}  // namespace airground::perception
