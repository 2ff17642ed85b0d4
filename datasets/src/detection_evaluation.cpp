#include "airground/datasets/detection_evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include <opencv2/core.hpp>
#include <visp3/core/vpThetaUVector.h>

#include "airground/core/yaml_reader.h"
#include "airground/datasets/dataset_format.h"
#include "airground/perception/apriltag_detector.h"
#include "airground/perception/floor_view.h"
#include "airground/perception/image_file.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/marker_dictionary.h"
#include "airground/perception/marker_fusion.h"
#include "airground/perception/marker_localizer.h"

namespace airground::datasets {
namespace {

using perception::MarkerDetection;

cv::Point2d centroid(const std::array<vpImagePoint, 4>& q) {
  cv::Point2d c(0, 0);
  for (const vpImagePoint& p : q) c += cv::Point2d(p.get_u(), p.get_v());
  return c * 0.25;
}

double meanSidePx(const std::array<vpImagePoint, 4>& q) {
  double s = 0.0;
  for (int k = 0; k < 4; ++k) s += vpImagePoint::distance(q[k], q[(k + 1) % 4]);
  return 0.25 * s;
}

double cornerRms(const std::array<vpImagePoint, 4>& a, const std::array<vpImagePoint, 4>& b) {
  double s = 0.0;
  for (int k = 0; k < 4; ++k) s += vpImagePoint::sqrDistance(a[k], b[k]);
  return std::sqrt(s / 4.0);
}

double rotationErrorDeg(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  const vpThetaUVector tu(a.getRotationMatrix().t() * b.getRotationMatrix());
  return std::sqrt(tu[0] * tu[0] + tu[1] * tu[1] + tu[2] * tu[2]) * 180.0 / M_PI;
}

/// The dictionary to give a detector for markers of `dictionary`, or nothing when that
/// detector cannot read them (ViSP's AprilTag detector reads AprilTag families only).
std::optional<std::string> dictionaryFor(const std::string& detector, const std::string& dictionary) {
  const std::string family = aprilTagFamilyOf(dictionary);
  const bool april = perception::aprilTagFamily(family).ok();
  if (detector == "apriltag") return april ? std::optional<std::string>(family) : std::nullopt;
  // The ArUco detectors read AprilTag families through OpenCV's APRILTAG_* dictionaries.
  if (april && perception::loadDictionary("APRILTAG_" + family).ok()) return "APRILTAG_" + family;
  if (perception::loadDictionary(dictionary).ok()) return dictionary;
  return std::nullopt;
}

/// A floor side range narrower than this ratio (±11% around its middle) is searched as the
/// single side a = f·d/h (the paper's mode): the detector's ±25% side tolerance covers it.
constexpr double kSingleSideSpread = 1.25;

/// The altitude a UAV would know: the camera's height over the floor, else the median
/// depth of the markers (a camera pose given as identity, as in ViSP's benchmark).
double frameAltitude(const FrameTruth& t) {
  if (t.iTc[2][3] > 0.0) return t.iTc[2][3];
  std::vector<double> z;
  for (const MarkerTruth& m : t.markers) z.push_back(m.cTm[2][3]);
  if (z.empty()) return 0.0;
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  return z[z.size() / 2];
}

}  // namespace

double altitudeErrorFactor(const EvaluationParams& params, std::size_t frame) {
  if (params.altitude_error_pct == 0.0) return 1.0;
  std::seed_seq seq{static_cast<std::uint64_t>(params.altitude_error_seed), static_cast<std::uint64_t>(frame)};
  std::mt19937_64 rng(seq);
  const double e = params.altitude_error_pct / 100.0;
  return 1.0 + std::uniform_real_distribution<double>(-e, e)(rng);
}

Result<EvaluationResult> evaluateDetectors(const Dataset& dataset, const EvaluationParams& params,
                                           const EvaluationProgress& progress) {
  EvaluationResult result;
  result.detectors = params.detectors;
  result.dataset = dataset.root;
  for (const SkippedFrame& s : dataset.skipped) result.skipped.push_back(s.what);
  for (const std::string& d : params.detectors)
    if (std::find(std::begin(perception::kDetectorNames), std::end(perception::kDetectorNames), d) ==
        std::end(perception::kDetectorNames))
      return makeError("--detector: unknown detector '" + d + "' (expected " + perception::kDetectorNamesText + ")");
  if (!std::isfinite(params.altitude_error_pct) || params.altitude_error_pct < 0.0 ||
      params.altitude_error_pct >= 100.0) {
    std::ostringstream value;
    value << params.altitude_error_pct;
    return makeError("--altitude-error: " + value.str() + " is not a percentage in [0, 100)");
  }
  if (params.altitude_error_pct > 0.0 && !params.known_altitude)
    return makeError("--altitude-error: the robust detector is given no altitude (--unknown-altitude)");
  // Without a camera (a folder of images) there are detections and latency, but no poses.
  std::optional<perception::CameraModel> camera;
  if (dataset.info.camera) {
    camera.emplace();
    camera->intrinsics = dataset.info.camera->intrinsics;
    camera->width = dataset.info.camera->width;
    camera->height = dataset.info.camera->height;
  }
  const std::string dataset_dictionary = params.dictionary.empty() ? dataset.info.dictionary : params.dictionary;
  if (dataset_dictionary.empty())
    return makeError("--dict: " + dataset.root + " does not say which marker dictionary it holds; give one");
  if (!isKnownDictionary(dataset_dictionary))
    return makeError("--dict: unknown dictionary " + quotedValue(dataset_dictionary));

  // One localizer per (detector, dictionary), built once: the robust detector is given each
  // frame's sides with the frame (a known altitude), no new detector. It poses the markers
  // it is asked to (place(), with each true marker's own side) and places them in I with the
  // truth's camera pose (the camera is the body: BTC = identity); no border gate, since a
  // marker cut by the border is counted apart (MarkerRecord::fully_visible).
  std::map<std::pair<std::string, std::string>, perception::MarkerLocalizer> localizers;
  perception::MarkerLocalizerParams localizer_params;
  localizer_params.camera = camera;
  localizer_params.marker_side_m = dataset.info.marker_side_m;
  localizer_params.margin_inside_image = 0.0;
  std::set<std::string> noted;
  std::set<std::string> warmed_up;  // detectors that ran once untimed
  // Observations per detector and physical marker (id, true position) for the fusion.
  struct PhysicalKey {
    int id;
    long x, y, z;  // true position in millimetres
    bool operator<(const PhysicalKey& o) const {
      return std::tie(id, x, y, z) < std::tie(o.id, o.x, o.y, o.z);
    }
  };
  std::map<std::string, std::map<PhysicalKey, std::pair<vpTranslationVector, std::vector<perception::MarkerObservation>>>> sightings;
  const bool camera_poses_known = dataset.info.layout == "airground";
  if (camera_poses_known) localizer_params.bTc = vpHomogeneousMatrix();

  std::size_t done = 0;
  for (std::size_t f = 0; f < dataset.frames.size(); ++f) {
    const DatasetFrame& frame = dataset.frames[f];
    const Result<vpImage<unsigned char>> image = perception::readGreyImage(frame.image);
    if (!image) {
      result.skipped.push_back(image.error().message);
      continue;
    }
    const vpImage<unsigned char>& I = *image;
    // A frame without ground truth is evaluated against an empty truth, but its
    // detections count as neither right nor false (FrameRecord::has_truth).
    static const FrameTruth kNoTruth;
    const FrameTruth& truth = frame.truth ? *frame.truth : kNoTruth;
    std::string dictionary = dataset_dictionary;
    if (params.dictionary.empty() && !truth.markers.empty() && !truth.markers.front().dictionary.empty())
      dictionary = truth.markers.front().dictionary;

    for (const std::string& name : params.detectors) {
      const auto dict = dictionaryFor(name, dictionary);
      if (!dict) {
        // Markers this detector cannot read are not counted against it.
        if (noted.insert(name + dictionary).second) {
          // An AprilTag family by name that this ViSP cannot read says why; another name is no
          // AprilTag family at all.
          const bool april_name = aprilTagFamilyOf(dictionary) != dictionary;
          const std::string why =
              name != "apriltag" ? "no ArUco dictionary of that name"
              : april_name       ? perception::aprilTagFamily(aprilTagFamilyOf(dictionary)).error().message
                                 : "ViSP's AprilTag detector reads AprilTag families only";
          result.notes.push_back(name + ": cannot read dictionary " + dictionary + " (" + why +
                                 "); its markers are not counted for it");
        }
        continue;
      }
      auto slot = localizers.find({name, *dict});
      if (slot == localizers.end()) {
        perception::DetectorChoice choice;
        choice.detector = name;
        choice.dictionary = *dict;
        auto made = perception::makeMarkerDetector(choice);
        if (!made) return makeError(name + ": " + made.error().message);
        auto localizer = perception::MarkerLocalizer::create(std::move(*made), localizer_params);
        if (!localizer) return makeError(name + ": " + localizer.error().message);
        slot = localizers.emplace(std::make_pair(name, *dict), std::move(*localizer)).first;
      }
      perception::MarkerLocalizer& localizer = slot->second;
      perception::FrameContext context;
      const double altitude_error = altitudeErrorFactor(params, f);
      const double altitude = frame.truth ? frameAltitude(truth) * altitude_error : 0.0;
      // The altitude gives a side only to markers of the dataset's side: an oblique set
      // draws each marker to subtend its own angle, so its markers' sides are not known.
      const double side = dataset.info.marker_side_m;
      const bool of_the_dataset_side = std::all_of(truth.markers.begin(), truth.markers.end(), [&](const MarkerTruth& m) {
        return std::abs(m.side_m - side) <= 1e-6 * side;
      });
      if (name == "robust" && camera && params.known_altitude && altitude > 0.0 && of_the_dataset_side) {
        context.camera_height_m = altitude;
        // A camera pose that tilts the view: the sides the floor in view allows (the
        // paper's a = f·d/z at each floor depth), unless one a covers them.
        if (truth.iTc[2][3] > 0.0) {
          if (const auto range = perception::floorSideRange(camera->intrinsics, truth.iTc, dataset.info.marker_side_m,
                                                            {static_cast<int>(I.getWidth()), static_cast<int>(I.getHeight())});
              range && range->max_px > kSingleSideSpread * range->min_px) {
            context.expected_side_range_px =
                perception::MarkerSideRange{range->min_px / altitude_error, range->max_px / altitude_error};
          }
        }
      }
      if (camera_poses_known && frame.truth) context.iTb = truth.iTc;
      FrameRecord fr;
      fr.detector = name;
      fr.frame = f;
      fr.has_truth = frame.truth.has_value();
      fr.altitude_given = localizer.expectedSides(context).has_value();
      if (const Status takes = localizer.detector().checkImage(I.getWidth(), I.getHeight()); !takes) {
        result.skipped.push_back(frame.image + ": " + name + ": " + takes.error().message);
        continue;
      }
      // A detector's first detection also pays one-time set-up (OpenCV's thread pool,
      // first allocations): it runs once untimed, so that latency is the detection alone.
      if (warmed_up.insert(name).second) localizer.detect(I, context);
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<MarkerDetection> detections = localizer.detect(I, context);
      fr.detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      fr.detections = static_cast<int>(detections.size());
      for (const MarkerDetection& d : detections) fr.ids.push_back(d.id);
      result.frames.push_back(fr);
      if (!frame.truth) continue;

      // Match: each detection to the true marker whose centroid is nearest (within the
      // fraction of its side), preferring one with the same id.
      std::vector<int> truth_of(detections.size(), -1);
      for (std::size_t d = 0; d < detections.size(); ++d) {
        const cv::Point2d c = centroid(detections[d].corners);
        double best = 1e18;
        for (std::size_t t = 0; t < truth.markers.size(); ++t) {
          const MarkerTruth& m = truth.markers[t];
          const double dist = cv::norm(c - centroid(m.corners));
          if (dist > params.match_fraction_of_side * meanSidePx(m.corners)) continue;
          const double score = dist + (m.id == detections[d].id ? 0.0 : 1e9);
          if (score < best) {
            best = score;
            truth_of[d] = static_cast<int>(t);
          }
        }
        if (truth_of[d] < 0) result.false_detections.push_back({name, f, detections[d].id});
      }
      for (std::size_t t = 0; t < truth.markers.size(); ++t) {
        const MarkerTruth& m = truth.markers[t];
        MarkerRecord r;
        r.detector = name;
        r.frame = f;
        r.id = m.id;
        r.distance_m = m.cTm[2][3];
        r.view_angle_deg = viewAngleDeg(m.cTm);
        r.side_px = meanSidePx(m.corners);
        r.perturbations = m.perturbations;
        r.fully_visible = m.fully_visible;
        const MarkerDetection* hit = nullptr;
        for (std::size_t d = 0; d < detections.size(); ++d) {
          if (truth_of[d] != static_cast<int>(t)) continue;
          if (detections[d].id == m.id) {
            if (!hit) hit = &detections[d];
          } else {
            r.wrong_id = true;
          }
        }
        if (hit) {
          r.detected = true;
          r.corner_rms_px = cornerRms(hit->corners, m.corners);
          r.corner_offset_px = outwardCornerOffsetPx(hit->corners, m.corners);
          // Posed with this marker's true side (a dataset may mix sizes, as ViSP's benchmark does).
          const perception::LocalizedMarker placed = localizer.place(*hit, m.side_m, context);
          if (placed.detection.cMo) {
            const vpHomogeneousMatrix& cMo = *placed.detection.cMo;
            r.has_pose = true;
            const vpTranslationVector e = cMo.getTranslationVector() - m.cTm.getTranslationVector();
            r.translation_error_m = e.frobeniusNorm();
            r.translation_error_pct = 100.0 * r.translation_error_m / m.cTm.getTranslationVector().frobeniusNorm();
            r.rotation_error_deg = rotationErrorDeg(cMo, m.cTm);
            if (placed.iTm) {
              const vpTranslationVector p = m.iTm.getTranslationVector();
              const PhysicalKey key{m.id, std::lround(p[0] * 1000), std::lround(p[1] * 1000), std::lround(p[2] * 1000)};
              auto& entry = sightings[name][key];
              entry.first = p;
              entry.second.push_back(placed.observation());
            }
          }
        }
        result.markers.push_back(std::move(r));
      }
    }
    if (progress) progress(++done, dataset.frames.size());
  }
  for (const auto& [name, per_marker] : sightings)
    for (const auto& [key, entry] : per_marker) {
      const Eigen::Vector3d truth_p(entry.first[0], entry.first[1], entry.first[2]);
      FusedMarkerRecord fr;
      fr.detector = name;
      fr.id = key.id;
      fr.observations = static_cast<int>(entry.second.size());
      fr.mean_error_m = (perception::fuseByMean(entry.second).position - truth_p).norm();
      fr.robust_error_m = (perception::fuseRobust(entry.second).position - truth_p).norm();
      result.fused.push_back(fr);
    }
  return result;
}

double outwardCornerOffsetPx(const std::array<vpImagePoint, 4>& detected, const std::array<vpImagePoint, 4>& truth) {
  const cv::Point2d c = centroid(truth);
  double s = 0.0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d t(truth[k].get_u(), truth[k].get_v());
    const cv::Point2d outward = (t - c) / cv::norm(t - c);
    s += (cv::Point2d(detected[k].get_u(), detected[k].get_v()) - t).dot(outward);
  }
  return s / 4.0;
}

Statistic statistic(std::vector<double> v) {
  Statistic s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  auto quantile = [&](double q) {  // linear interpolation between order statistics
    const double pos = q * (v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(pos);
    const double f = pos - i;
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
  };
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  return s;
}

DetectorSummary summarize(const std::vector<const MarkerRecord*>& records) {
  DetectorSummary s;
  std::vector<double> corners, offsets, t_mm, t_pct, r_deg;
  for (const MarkerRecord* r : records) {
    ++s.markers;
    s.wrong_ids += r->wrong_id;
    if (!r->detected) continue;
    ++s.detected;
    corners.push_back(r->corner_rms_px);
    offsets.push_back(r->corner_offset_px);
    if (r->has_pose) {
      t_mm.push_back(r->translation_error_m * 1000.0);
      t_pct.push_back(r->translation_error_pct);
      r_deg.push_back(r->rotation_error_deg);
    }
  }
  s.recall = s.markers ? static_cast<double>(s.detected) / s.markers : 0.0;
  s.corner_rms_px = statistic(corners);
  s.corner_offset_px = statistic(offsets);
  s.translation_error_mm = statistic(t_mm);
  s.translation_error_pct = statistic(t_pct);
  s.rotation_error_deg = statistic(r_deg);
  return s;
}

std::vector<const MarkerRecord*> select(const EvaluationResult& result, const std::string& detector,
                                        const std::function<bool(const MarkerRecord&)>& keep) {
  std::vector<const MarkerRecord*> out;
  for (const MarkerRecord& r : result.markers)
    if (r.detector == detector && (!keep || keep(r))) out.push_back(&r);
  return out;
}

bool isFullyVisible(const MarkerRecord& r) { return r.fully_visible; }
bool isPartial(const MarkerRecord& r) { return !r.fully_visible; }

DetectorOverall overall(const EvaluationResult& result, const std::string& detector) {
  DetectorOverall o;
  o.summary = summarize(select(result, detector, isFullyVisible));
  o.partial = summarize(select(result, detector, isPartial));
  std::vector<double> ms;
  for (const FrameRecord& f : result.frames)
    if (f.detector == detector) {
      ms.push_back(f.detect_ms);
      ++o.frames;
      o.detections_all_frames += f.detections;
      if (f.has_truth) o.detections += f.detections;
    }
  for (const FalseDetection& f : result.false_detections) o.false_detections += f.detector == detector;
  o.precision = o.detections ? 1.0 - static_cast<double>(o.false_detections + o.summary.wrong_ids + o.partial.wrong_ids) / o.detections : 0.0;
  o.precision = std::max(0.0, o.precision);
  o.latency_ms = statistic(ms);
  std::vector<double> mean_mm, robust_mm;
  for (const FusedMarkerRecord& f : result.fused)
    if (f.detector == detector) {
      mean_mm.push_back(f.mean_error_m * 1000.0);
      robust_mm.push_back(f.robust_error_m * 1000.0);
    }
  o.fused_mean_error_mm = statistic(mean_mm);
  o.fused_robust_error_mm = statistic(robust_mm);
  return o;
}

bool inPerturbationGroup(const MarkerRecord& r, const std::string& group) {
  if (group == "clean") return r.perturbations.empty();
  return std::find(r.perturbations.begin(), r.perturbations.end(), group) != r.perturbations.end();
}

std::vector<std::string> perturbationGroups(const EvaluationResult& result) {
  std::set<std::string> seen;
  for (const MarkerRecord& r : result.markers) seen.insert(r.perturbations.begin(), r.perturbations.end());
  std::vector<std::string> groups;
  if (!result.markers.empty()) groups.push_back("clean");  // no records, no breakdown
  groups.insert(groups.end(), seen.begin(), seen.end());
  return groups;
}

double viewAngleDeg(const vpHomogeneousMatrix& cTm) {
  const vpColVector normal = cTm.getRotationMatrix().getCol(2);
  const vpColVector to_camera{-cTm[0][3], -cTm[1][3], -cTm[2][3]};
  const double n = to_camera.frobeniusNorm();
  if (!(n > 0.0)) return 0.0;
  const double c = std::clamp(std::abs(vpColVector::dotProd(normal, to_camera)) / n, 0.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

std::vector<double> viewAngleBands(const EvaluationResult& result, double band_deg) {
  std::set<double> bands;
  for (const MarkerRecord& r : result.markers) bands.insert(std::floor(r.view_angle_deg / band_deg) * band_deg);
  return {bands.begin(), bands.end()};
}

std::vector<double> distanceBands(const EvaluationResult& result, double band_m) {
  std::set<double> bands;
  for (const MarkerRecord& r : result.markers) bands.insert(std::floor(r.distance_m / band_m) * band_m);
  return {bands.begin(), bands.end()};
}

}  // namespace airground::datasets
