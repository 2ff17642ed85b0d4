#pragma once
// The interface every marker detector of this project implements (robust, OpenCV ArUco
// baseline, AprilTag). It is a vpDetectorBase, so a ViSP user drives it the way they drive
// vpDetectorAprilTag: detect(I), then getNbObjects(), getPolygon(i), getMessage(i), and
// detections() for ids, refined corners and poses. After setPoseEstimation(camera, side),
// every detect() also fills each detection's cMo, reprojection error and ambiguity.

#include <optional>
#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/detection/vpDetectorBase.h>

#include "airground/core/result.h"

#include "airground/perception/camera_model.h"
#include "airground/perception/candidate_detector.h"
#include "airground/perception/marker_detection.h"
#include "airground/perception/marker_pose.h"

namespace airground::perception {

class MarkerDetector : public vpDetectorBase {
public:
  ~MarkerDetector() override = default;

  /// Detects markers in a grey image; returns true when at least one was found.
  /// Fills vpDetectorBase's polygons (corners as vpImagePoint), messages ("id N") and count.
  /// An image checkImage refuses gives no detection and never reaches the library.
  bool detect(const vpImage<unsigned char>& I) override;
  /// The same, for an image in which a marker's side is expected to be `expected_side_px`
  /// pixels (a = f·d/z, paper III.A.3), like vpDetectorAprilTag::detect(I, tagSize, …): the
  /// size is given per call, nothing is rebuilt. A detector that uses no size (the OpenCV
  /// and AprilTag baselines) ignores it; nullopt is detect(I).
  bool detect(const vpImage<unsigned char>& I, std::optional<double> expected_side_px);
  /// … or to lie in `expected_sides_px` (a tilted camera sees the floor at several depths,
  /// floor_view.h); [a, a] is the single side a.
  bool detect(const vpImage<unsigned char>& I, const MarkerSideRange& expected_sides_px);

  /// Ok when this detector can take an image of width × height pixels; else why not, in
  /// words that name the detector (e.g. the AprilTag library crashes on images 2 px high).
  /// Callers that must say why a frame gave nothing ask before detect().
  virtual Status checkImage(unsigned width, unsigned height) const;

  /// The detections of the last detect() call.
  const std::vector<MarkerDetection>& detections() const { return detections_; }

  /// From now on detect() estimates the pose CTM of each marker, of side `marker_side_m`
  /// metres, seen by `camera` (see marker_pose.h).
  void setPoseEstimation(const CameraModel& camera, double marker_side_m,
                         const MarkerPoseParams& params = {});
  /// detect() stops estimating poses.
  void clearPoseEstimation() { pose_.reset(); }

protected:
  /// The detector proper: called by detect() with the image; returns its detections.
  virtual std::vector<MarkerDetection> detectMarkers(const vpImage<unsigned char>& I) = 0;
  /// Called by detect(I, sides); a detector that can use the size overrides it. By default
  /// the size is ignored: detectMarkers(I).
  virtual std::vector<MarkerDetection> detectMarkersOfSides(const vpImage<unsigned char>& I,
                                                            const MarkerSideRange& expected_sides_px);

private:
  /// What every detect() does after the detector: poses, and vpDetectorBase's fields.
  bool finishDetection();

  struct PoseSetup {
    CameraModel camera;
    double marker_side_m = 0.0;
    MarkerPoseParams params;
  };
  std::vector<MarkerDetection> detections_;
  std::optional<PoseSetup> pose_;
};

}  // namespace airground::perception
