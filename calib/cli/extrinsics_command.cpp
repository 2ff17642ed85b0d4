// `airground calib extrinsics`: hand-eye calibration of BTC from a pose-pairs file.

#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <visp3/core/vpImageConvert.h>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRxyzVector.h>

#include "airground/calib/extrinsics_file.h"
#include "airground/core/input_file.h"
#include "airground/calib/hand_eye_calibration.h"
#include "airground/calib/pattern_detector.h"
#include "airground/calib/pose_pairs_file.h"
#include "airground/perception/image_file.h"
#include "calib_cli.h"

namespace airground::calib {

namespace {

struct ExtrinsicsOptions {
  std::string pairs_path;
  std::string output_path;
  std::string camera_path;
  std::string report_path;
  std::string truth_path;
  bool force = false;
};

/// Smallest image a target is looked for in, px a side.
constexpr int kMinTargetImageSide = 16;
/// Largest image file read, bytes (a 32767 x 32767 PNG of noise is ~1 GiB).
constexpr std::uintmax_t kMaxImageBytes = std::uintmax_t{1} << 30;

/// CTO of the target seen in an image (pattern points, solvePnP with the intrinsics).
Result<vpHomogeneousMatrix> targetPoseFromImage(const std::string& image, const PatternSpec& target,
                                                const PinholeCamera& camera) {
  if (Status readable = checkInputFile(image, kMaxImageBytes); !readable) return readable.error();
  // The header is checked (format, size limit) before any pixel is decoded.
  const Result<vpImage<unsigned char>> decoded = perception::readGreyImage(image);
  if (!decoded) return decoded.error();
  cv::Vec3d rvec, tvec;
  try {
    cv::Mat grey;
    vpImageConvert::convert(*decoded, grey);
    // Smaller than any target can be found in (OpenCV's detectors assert on a 1x1 image).
    if (grey.cols < kMinTargetImageSide || grey.rows < kMinTargetImageSide)
      return makeError(image + ": image " + std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                       " is smaller than " + std::to_string(kMinTargetImageSide) + "x" + std::to_string(kMinTargetImageSide) +
                       " px, too small to find a target in");
    const PatternObservation observation = detectPattern(grey, target);
    if (!observation.found) return makeError(image + ": " + observation.reason);
    if (!cv::solvePnP(observation.object_points, observation.image_points, camera.K, camera.distortion, rvec, tvec,
                      false, cv::SOLVEPNP_IPPE)) {
      return makeError(image + ": the target's pose could not be estimated");
    }
    cv::solvePnPRefineLM(observation.object_points, observation.image_points, camera.K, camera.distortion, rvec,
                         tvec);
  } catch (const cv::Exception& e) {
    // Degenerate input (collinear points, a singular camera matrix, an odd image) makes OpenCV throw.
    return makeError(image + ": the target's pose could not be estimated (" + oneLine(e.err) + ")");
  }
  return poseFromRvecTvec(rvec, tvec);
}

void printPose(const std::string& label, const vpHomogeneousMatrix& T) {
  const vpRxyzVector rxyz(T.getRotationMatrix());
  const vpQuaternionVector q(T.getRotationMatrix());
  std::cout << label << " translation (m) " << std::setprecision(6) << T[0][3] << " " << T[1][3] << " " << T[2][3]
            << "  rxyz (deg) " << vpMath::deg(rxyz[0]) << " " << vpMath::deg(rxyz[1]) << " " << vpMath::deg(rxyz[2])
            << "  quaternion wxyz " << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << "\n";
}

int runExtrinsics(const ExtrinsicsOptions& o) {
  auto file = readPosePairsFile(o.pairs_path);
  if (!file) {
    std::cerr << "calib extrinsics: " << file.error().message << "\n";
    return 2;
  }
  // What is read or written besides the pairs, before the solve: a truth file that does not
  // read or an output path that cannot be written is refused now, not after it.
  std::optional<CameraExtrinsics> truth;
  if (!o.truth_path.empty()) {
    auto t = readExtrinsicsFile(o.truth_path);
    if (!t) {
      std::cerr << "calib extrinsics: --truth: " << t.error().message << "\n";
      return 2;
    }
    truth = *t;
  }
  if (const Status writable = checkOutputFiles({o.output_path, o.report_path}); !writable) {
    std::cerr << "calib extrinsics: " << writable.error().message << "\n";
    return 2;
  }
  std::optional<PinholeCamera> camera;
  const std::string camera_path = o.camera_path.empty() ? file->camera : o.camera_path;
  std::vector<HandEyePair> pairs;
  std::vector<std::string> skipped;
  for (size_t i = 0; i < file->pairs.size(); ++i) {
    const PosePairEntry& entry = file->pairs[i];
    showProgress(i, file->pairs.size(), entry.name);
    if (entry.cTo) {
      pairs.push_back({entry.name, entry.iTb, *entry.cTo});
      continue;
    }
    if (!camera) {
      auto c = readCamera(camera_path);
      if (!c) {
        std::cerr << "calib extrinsics: " << c.error().message << "\n";
        return 2;
      }
      camera = *c;
    }
    auto cTo = targetPoseFromImage(entry.image, *file->target, *camera);
    if (!cTo) {
      skipped.push_back(entry.name + ": " + cTo.error().message);
      continue;
    }
    pairs.push_back({entry.name, entry.iTb, *cTo});
  }
  showProgress(file->pairs.size(), file->pairs.size(), "");
  for (const std::string& s : skipped) std::cout << "skipped " << s << "\n";

  auto result = calibrateHandEye(pairs);
  if (!result) {
    // Say why pairs are missing: the skipped ones were listed on stdout, this line is the error.
    const std::string why = skipped.empty() ? "" : " (" + std::to_string(skipped.size()) + " skipped, first " + skipped.front() + ")";
    std::cerr << "calib extrinsics: " << o.pairs_path << ": " << result.error().message << why << "\n";
    return 1;
  }
  std::cout << "pair  translation residual (mm)  rotation residual (deg)\n";
  for (const PairResidual& r : result->residuals) {
    std::cout << r.name << "  " << std::fixed << std::setprecision(3) << 1000.0 * r.translation_m << "  "
              << std::setprecision(4) << r.rotation_deg << "\n";
  }
  std::cout << "RMS residual " << std::setprecision(3) << 1000.0 * result->rms_translation_m << " mm, "
            << std::setprecision(4) << result->rms_rotation_deg << " deg over " << pairs.size() << " pairs\n";
  std::cout.unsetf(std::ios::floatfield);
  printPose("BTC (visp)", result->bTc);
  for (const HandEyeCrossCheck& check : result->cross_checks) {
    std::cout << "cross-check " << check.method << ": differs from visp by " << std::setprecision(3)
              << 1000.0 * check.translation_diff_m << " mm, " << check.rotation_diff_deg << " deg"
              << (check.agrees ? "" : "  DISAGREES") << (check.note.empty() ? "" : ": " + check.note)
              << "\n";
  }
  if (truth) {
    std::cout << "against truth: translation error " << std::setprecision(4)
              << 1000.0 * translationDistance(result->bTc, truth->bTc) << " mm, rotation error "
              << rotationAngleDeg(result->bTc, truth->bTc) << " deg\n";
  }
  for (const std::string& problem : result->degeneracies) std::cout << "WARNING degenerate motion: " << problem << "\n";
  int status = 0;

  if (!o.report_path.empty()) {
    nlohmann::json j;
    for (const PairResidual& r : result->residuals) {
      j["pairs"].push_back({{"name", r.name}, {"translation_m", r.translation_m}, {"rotation_deg", r.rotation_deg}});
    }
    j["skipped"] = skipped;
    j["rms_translation_m"] = result->rms_translation_m;
    j["rms_rotation_deg"] = result->rms_rotation_deg;
    j["degeneracies"] = result->degeneracies;
    for (const HandEyeCrossCheck& c : result->cross_checks) {
      j["cross_checks"].push_back({{"method", c.method}, {"translation_diff_m", c.translation_diff_m}, {"rotation_diff_deg", c.rotation_diff_deg}, {"agrees", c.agrees}, {"note", c.note}});
    }
    std::vector<double> m;
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 4; ++c) m.push_back(result->bTc[r][c]);
    }
    j["BTC_matrix"] = m;
    // A report that cannot be written does not keep the extrinsics from being written.
    if (const Status written = writeFileAtomically(o.report_path, j.dump(2) + "\n"); !written) {
      std::cerr << "calib extrinsics: --report: " << written.error().message << "\n";
      status = 1;
    }
  }
  if (!result->degeneracies.empty() && !o.force) {
    std::cerr << "calib extrinsics: the motions do not determine BTC; " << o.output_path
              << " not written (--force writes it anyway)\n";
    return 3;
  }
  CameraExtrinsics extrinsics;
  extrinsics.bTc = result->bTc;
  extrinsics.provenance = ExtrinsicsProvenance{"visp-hand-eye", static_cast<int>(pairs.size()),
                                               result->rms_translation_m, result->rms_rotation_deg};
  if (Status written = writeExtrinsicsFile(o.output_path, extrinsics); !written) {
    std::cerr << "calib extrinsics: " << written.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << o.output_path << "\n";
  return status;
}

}  // namespace

void addExtrinsicsCommand(CLI::App& calib, int& exit_code) {
  auto options = std::make_shared<ExtrinsicsOptions>();
  CLI::App* cmd = calib.add_subcommand("extrinsics", "Camera-to-body (hand-eye) calibration from pose pairs");
  cmd->add_option("--pairs", options->pairs_path, "pose-pairs file (docs/calibration.md)")->required();
  cmd->add_option("-o,--output", options->output_path, "extrinsics YAML to write")->required();
  cmd->add_option("--camera", options->camera_path, "camera file for image pairs (overrides the pairs file's)");
  cmd->add_option("--report", options->report_path, "JSON report to write");
  cmd->add_option("--truth", options->truth_path, "extrinsics file of the true BTC (synthetic data): print the errors");
  cmd->add_flag("--force", options->force, "write the file even when the motions are degenerate");
  cmd->callback([options, &exit_code] {
    exit_code = runGuarded("calib extrinsics", [&] { return runExtrinsics(*options); });
  });
}

}  // namespace airground::calib
