#pragma once
// Runs marker detectors on the frames of a dataset and compares them with the ground truth:
// per detector, per marker in view, whether it was found with the right id, how far its
// corners are from the truth, and the error of the pose estimated from them; per frame, the
// detection latency; per physical marker, the error of the fused position when the camera
// poses are known. summarize() turns a selection of these records into the figures of
// `airground dataset eval` (recall, precision, wrong ids, corner RMS, pose errors,
// latency), which breakdowns by perturbation and by distance band reuse.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpImagePoint.h>

#include "airground/core/result.h"
#include "airground/datasets/dataset.h"

namespace airground::datasets {

struct EvaluationParams {
  std::vector<std::string> detectors = {"robust", "opencv", "apriltag"};
  /// Give the robust detector the expected marker side a = f·d/z from the camera altitude
  /// (the paper's setting: the UAV knows its altitude); otherwise it searches a range.
  bool known_altitude = true;
  /// With a known altitude: a relative error, uniform in ±this percentage, drawn per frame
  /// and multiplied into the altitude given to the robust detector — an altimeter's error,
  /// to see how the detector's side tolerance copes. 0: the exact altitude. In [0, 100).
  double altitude_error_pct = 0.0;
  /// Seed of that error; frame k's error depends on (seed, k) only.
  std::uint64_t altitude_error_seed = 1;
  /// The markers' dictionary, for every detector; empty: the dataset's (a folder of images
  /// names none, so it needs one).
  std::string dictionary;
  /// A detection lies on a true marker when their corner centroids are closer than this
  /// fraction of the true marker's side in pixels.
  double match_fraction_of_side = 0.5;
  /// Width of the distance bands of the breakdown (metres, camera-to-marker depth).
  double distance_band_m = 0.2;
  /// Width of the view-angle bands of the breakdown (degrees from head-on).
  double view_angle_band_deg = 10.0;
};

/// One true marker in one frame, as one detector saw it.
struct MarkerRecord {
  std::string detector;
  std::size_t frame = 0;
  int id = -1;
  double distance_m = 0.0;  ///< depth of the marker in the camera frame
  /// Angle between the marker's normal and its line of sight (0: seen head-on), degrees.
  double view_angle_deg = 0.0;
  double side_px = 0.0;     ///< mean side of its true corners in the image
  std::vector<std::string> perturbations;
  bool fully_visible = false;
  bool detected = false;    ///< found with its id
  bool wrong_id = false;    ///< a detection on it decoded another id
  double corner_rms_px = 0.0;  ///< when detected
  /// When detected: the mean over the four corners of the corner error along the true
  /// corner's direction from the true centre, outward positive. A detector whose corners
  /// come from contour pixel centres shows a negative offset (inside the true edge).
  double corner_offset_px = 0.0;
  bool has_pose = false;
  double translation_error_m = 0.0, translation_error_pct = 0.0, rotation_error_deg = 0.0;
};

/// One detection that lies on no true marker.
struct FalseDetection {
  std::string detector;
  std::size_t frame = 0;
  int id = -1;
};

struct FrameRecord {
  std::string detector;
  std::size_t frame = 0;
  double detect_ms = 0.0;
  int detections = 0;
  std::vector<int> ids;    ///< the ids it decoded
  bool has_truth = false;  ///< false: detections only (a folder of images, a recording)
  /// The robust detector was given a = f·d/z from this frame's camera height (known
  /// altitude asked for, and the frame has a camera pose and the dataset a camera).
  bool altitude_given = false;
};

/// The fused inertial position of one physical marker (same id, same true position) over
/// the frames where a detector posed it, and its error (camera poses from the truth).
struct FusedMarkerRecord {
  std::string detector;
  int id = -1;
  int observations = 0;
  double mean_error_m = 0.0;    ///< the paper's mean of the position estimates
  double robust_error_m = 0.0;  ///< robust fusion (perception/marker_fusion.h)
};

struct EvaluationResult {
  std::vector<std::string> detectors;
  std::string dataset;
  std::vector<MarkerRecord> markers;
  std::vector<FalseDetection> false_detections;
  std::vector<FrameRecord> frames;
  std::vector<FusedMarkerRecord> fused;
  std::vector<std::string> skipped;  ///< frames not evaluated, and why
  std::vector<std::string> notes;    ///< e.g. a detector that cannot read the dictionary
};

/// Per-frame progress callback (frames done, frames total).
using EvaluationProgress = std::function<void(std::size_t, std::size_t)>;

/// The factor (1 + e) applied to frame `frame`'s altitude, e uniform in ±altitude_error_pct %.
double altitudeErrorFactor(const EvaluationParams& params, std::size_t frame);

/// Fails on an unknown detector name or dictionary, or an altitude error outside [0, 100) %; frames whose image cannot be read are
/// skipped (EvaluationResult::skipped) and the others evaluated. Frames without ground
/// truth give detections and latency only; without a camera, no poses.
Result<EvaluationResult> evaluateDetectors(const Dataset& dataset, const EvaluationParams& params,
                                           const EvaluationProgress& progress = {});

/// The angle, in degrees, between the normal of a marker at pose cTm and the line of sight
/// from the camera to its centre (0 when the camera sees it head-on).
double viewAngleDeg(const vpHomogeneousMatrix& cTm);

/// The lower ends of the view-angle bands the records fall in, ascending.
std::vector<double> viewAngleBands(const EvaluationResult& result, double band_deg);

/// MarkerRecord::corner_offset_px: the mean over the four corners of (detected − true)
/// along the unit vector from the true corners' centroid to the true corner.
double outwardCornerOffsetPx(const std::array<vpImagePoint, 4>& detected, const std::array<vpImagePoint, 4>& truth);

struct Statistic {
  std::size_t n = 0;
  double mean = 0.0, median = 0.0, p95 = 0.0;
};
Statistic statistic(std::vector<double> values);

/// The figures of one detector over a selection of marker records.
struct DetectorSummary {
  std::size_t markers = 0, detected = 0, wrong_ids = 0;
  double recall = 0.0;
  Statistic corner_rms_px, corner_offset_px, translation_error_mm, translation_error_pct, rotation_error_deg;
};
DetectorSummary summarize(const std::vector<const MarkerRecord*>& records);

/// The overall figures of one detector, with precision and latency.
struct DetectorOverall {
  /// Over the fully visible markers only: the detectors drop candidates that touch the image
  /// border on purpose, so a marker cut by the border (or hidden by an obstacle) is not a
  /// miss. The accuracy suite judges on the same selection.
  DetectorSummary summary;
  /// Over the markers that are not fully visible (cut by the border, occluded).
  DetectorSummary partial;
  std::size_t frames = 0;                 ///< frames it ran on, with or without ground truth
  std::size_t detections_all_frames = 0;  ///< detections in all of them
  /// Detections in frames with ground truth, and those that lie on no true marker.
  std::size_t detections = 0, false_detections = 0;
  /// 1 − (false detections + wrong ids on any marker, partial ones included) / detections.
  double precision = 0.0;
  Statistic latency_ms;
  Statistic fused_mean_error_mm, fused_robust_error_mm;
};
DetectorOverall overall(const EvaluationResult& result, const std::string& detector);

/// The selections of DetectorOverall::summary and DetectorOverall::partial.
bool isFullyVisible(const MarkerRecord& r);
bool isPartial(const MarkerRecord& r);

/// Records of one detector, optionally restricted by a predicate.
std::vector<const MarkerRecord*> select(const EvaluationResult& result, const std::string& detector,
                                        const std::function<bool(const MarkerRecord&)>& keep = {});

/// The breakdown keys: "clean" and each perturbation seen in the records.
std::vector<std::string> perturbationGroups(const EvaluationResult& result);
bool inPerturbationGroup(const MarkerRecord& r, const std::string& group);

/// Lower edges of the distance bands that hold records.
std::vector<double> distanceBands(const EvaluationResult& result, double band_m);

}  // namespace airground::datasets
