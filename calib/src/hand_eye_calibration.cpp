#include "airground/calib/hand_eye_calibration.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <fcntl.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/vision/vpHandEyeCalibration.h>

namespace airground::calib {

double translationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  return (a.getTranslationVector() - b.getTranslationVector()).frobeniusNorm();
}

double rotationAngleDeg(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  const vpRotationMatrix R = a.getRotationMatrix().t() * b.getRotationMatrix();
  return vpMath::deg(vpThetaUVector(R).getTheta());
}

std::vector<std::string> motionDegeneracies(const std::vector<HandEyePair>& pairs,
                                            const HandEyeParams& params) {
  // Relative body rotations between every two pairs, as rotation vectors θ·a.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double largest_deg = 0.0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    for (size_t j = i + 1; j < pairs.size(); ++j) {
      const vpThetaUVector tu((pairs[i].iTb.inverse() * pairs[j].iTb).getRotationMatrix());
      const Eigen::Vector3d w(tu[0], tu[1], tu[2]);
      scatter += w * w.transpose();
      largest_deg = std::max(largest_deg, vpMath::deg(w.norm()));
    }
  }
  std::vector<std::string> problems;
  if (largest_deg < params.min_rotation_deg) {
    problems.push_back("the body barely rotates between pairs (largest relative rotation " +
                       std::to_string(largest_deg) + " deg, pure translation): BTC's rotation is not determined");
    return problems;
  }
  const Eigen::Vector3d eigen = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  const double spread = std::sqrt(std::max(0.0, eigen[1]) / eigen[2]);
  if (spread < params.min_axis_spread) {
    problems.push_back("all relative rotations share one axis (axis spread " + std::to_string(spread) +
                       "): BTC's translation along that axis is not determined; tilt the body about two axes");
  }
  return problems;
}

namespace {

/// Sends what is printed on standard output to /dev/null while in scope:
/// vpHandEyeCalibration prints its residuals, and our stdout carries tables and JSON.
class SilencedStdout {
public:
  SilencedStdout() {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDOUT_FILENO);
    if (null >= 0) ::close(null);
  }
  ~SilencedStdout() {
    std::cout.flush();
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, STDOUT_FILENO);
      ::close(saved_);
    }
  }
  SilencedStdout(const SilencedStdout&) = delete;
  SilencedStdout& operator=(const SilencedStdout&) = delete;

private:
  int saved_ = -1;
};

/// "; degenerate motion: ..." when there are problems, so a failed solve says why.
std::string degeneracyNote(const std::vector<std::string>& problems) {
  std::string note;
  for (const std::string& p : problems) note += "; degenerate motion: " + p;
  return note;
}

/// Mean of poses: mean translation and the rotation nearest (Frobenius) to the mean matrix.
vpHomogeneousMatrix meanPose(const std::vector<vpHomogeneousMatrix>& poses) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const vpHomogeneousMatrix& p : poses) {
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 3; ++c) sum(r, c) += p[r][c];
      t[r] += p[r][3];
    }
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) {
    Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
    flip(2, 2) = -1;
    R = svd.matrixU() * flip * svd.matrixV().transpose();
  }
  t /= static_cast<double>(poses.size());
  vpHomogeneousMatrix mean;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 3; ++c) mean[r][c] = R(r, c);
    mean[r][3] = t[r];
  }
  return mean;
}

cv::Mat rotationOf(const vpHomogeneousMatrix& T) {
  cv::Mat R(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R.at<double>(r, c) = T[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  }
  return R;
}

cv::Mat translationOf(const vpHomogeneousMatrix& T) {
  return (cv::Mat_<double>(3, 1) << T[0][3], T[1][3], T[2][3]);
}

}  // namespace

Result<HandEyeCalibration> calibrateHandEye(const std::vector<HandEyePair>& pairs,
                                            const HandEyeParams& params) {
  if (static_cast<int>(pairs.size()) < params.min_pairs) {
    return makeError("fewer pose pairs than needed: " + std::to_string(pairs.size()) + " given, at least " +
                     std::to_string(params.min_pairs) + " are needed");
  }
  if (static_cast<int>(pairs.size()) > kMaxHandEyePairs) {
    return makeError(std::to_string(pairs.size()) + " pose pairs, more than the " + std::to_string(kMaxHandEyePairs) +
                     " calibrated at once (ViSP's solver time grows as the fourth power of the count)");
  }
  std::vector<vpHomogeneousMatrix> cTo, iTb;
  for (const HandEyePair& pair : pairs) {
    cTo.push_back(pair.cTo);
    iTb.push_back(pair.iTb);
  }
  HandEyeCalibration result;
  result.degeneracies = motionDegeneracies(pairs, params);
  try {
    const SilencedStdout silence;
    // ViSP's eye-in-hand names: rMe = ITB, cMo = CTO, eMc = BTC.
    if (vpHandEyeCalibration::calibrate(cTo, iTb, result.bTc) != 0) {
      return makeError("vpHandEyeCalibration::calibrate failed on these pairs" + degeneracyNote(result.degeneracies));
    }
  } catch (const vpException& e) {
    return makeError(std::string("vpHandEyeCalibration failed: ") + e.getStringMessage() +
                     degeneracyNote(result.degeneracies));
  }

  std::vector<vpHomogeneousMatrix> iTo;
  for (const HandEyePair& pair : pairs) iTo.push_back(pair.iTb * result.bTc * pair.cTo);
  result.iTo = meanPose(iTo);
  double sum_t = 0.0, sum_r = 0.0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    PairResidual residual{pairs[i].name, translationDistance(iTo[i], result.iTo),
                          rotationAngleDeg(iTo[i], result.iTo)};
    sum_t += residual.translation_m * residual.translation_m;
    sum_r += residual.rotation_deg * residual.rotation_deg;
    result.residuals.push_back(residual);
  }
  result.rms_translation_m = std::sqrt(sum_t / static_cast<double>(pairs.size()));
  result.rms_rotation_deg = std::sqrt(sum_r / static_cast<double>(pairs.size()));

  for (size_t i = 0; i < pairs.size(); ++i) {
    for (size_t j = i + 1; j < pairs.size(); ++j) {
      const double angle = rotationAngleDeg(pairs[i].iTb, pairs[j].iTb);
      ++result.motions;
      if (angle >= kOpenCvQuaternionSignLimitDeg) ++result.wide_motions;
      result.largest_motion_deg = std::max(result.largest_motion_deg, angle);
    }
  }
  // OpenCV's names: gripper2base = ITB, target2cam = CTO, cam2gripper = BTC.
  std::vector<cv::Mat> R_b, t_b, R_c, t_c;
  for (const HandEyePair& pair : pairs) {
    R_b.push_back(rotationOf(pair.iTb));
    t_b.push_back(translationOf(pair.iTb));
    R_c.push_back(rotationOf(pair.cTo));
    t_c.push_back(translationOf(pair.cTo));
  }
  const std::pair<const char*, cv::HandEyeCalibrationMethod> methods[] = {
      {"opencv-tsai", cv::CALIB_HAND_EYE_TSAI},
      {"opencv-park", cv::CALIB_HAND_EYE_PARK},
      {"opencv-horaud", cv::CALIB_HAND_EYE_HORAUD},
      {"opencv-daniilidis", cv::CALIB_HAND_EYE_DANIILIDIS}};
  for (const auto& [name, method] : methods) {
    cv::Mat R, t;
    try {
      cv::calibrateHandEye(R_b, t_b, R_c, t_c, R, t, method);
    } catch (const cv::Exception&) {
      continue;  // a cross-check that cannot run is left out, not fatal
    }
    vpHomogeneousMatrix bTc;
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 3; ++c) bTc[r][c] = R.at<double>(static_cast<int>(r), static_cast<int>(c));
      bTc[r][3] = t.at<double>(static_cast<int>(r));
    }
    HandEyeCrossCheck check{name, bTc, translationDistance(bTc, result.bTc), rotationAngleDeg(bTc, result.bTc), true, ""};
    check.agrees = check.translation_diff_m <= params.cross_check_tolerance_m &&
                   check.rotation_diff_deg <= params.cross_check_tolerance_deg;
    if (!check.agrees) {
      char note[320];
      if (result.wide_motions > 0 && method != cv::CALIB_HAND_EYE_PARK) {  // Park's uses no quaternions
        std::snprintf(note, sizeof note,
                      "%d of the %d relative body motions turn by %.0f deg or more (largest %.1f deg), where "
                      "OpenCV 4.6 gives the body's and the camera's motion quaternions opposite signs "
                      "(opencv/opencv#24871, fixed upstream after 4.6 by opencv/opencv#24897)",
                      result.wide_motions, result.motions, kOpenCvQuaternionSignLimitDeg, result.largest_motion_deg);
      } else {
        std::snprintf(note, sizeof note,
                      "no relative motion reaches %.0f deg (largest %.1f deg), so not OpenCV 4.6's quaternion-sign "
                      "failure: the methods weigh noisy pairs differently, or a pair is bad",
                      kOpenCvQuaternionSignLimitDeg, result.largest_motion_deg);
      }
      check.note = note;
    }
    result.cross_checks.push_back(check);
  }
  return result;
}

}  // namespace airground::calib
