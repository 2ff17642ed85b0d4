#include "airground/perception/marker_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <visp3/core/vpException.h>
#include <visp3/core/vpPoint.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>
#include <visp3/vision/vpPose.h>

namespace airground::perception {
namespace {

vpHomogeneousMatrix fromRodrigues(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  vpHomogeneousMatrix M;
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) M[i][j] = R(static_cast<int>(i), static_cast<int>(j));
    M[i][3] = tvec.at<double>(static_cast<int>(i));
  }
  return M;
}

// Refines cMo in place by vpPose's virtual visual servoing; keeps the start on failure.
void refineByVirtualVisualServoing(const std::array<std::array<double, 3>, 4>& object,
                                   const std::array<std::array<double, 2>, 4>& image,
                                   const MarkerPoseParams& params, vpHomogeneousMatrix& cMo) {
  vpPose pose;
  for (size_t i = 0; i < 4; ++i) {
    vpPoint p(object[i][0], object[i][1], object[i][2]);
    p.set_x(image[i][0]);
    p.set_y(image[i][1]);
    pose.addPoint(p);
  }
  pose.setVvsIterMax(params.vvs_max_iterations);
  pose.setVvsEpsilon(params.vvs_epsilon);
  vpHomogeneousMatrix refined = cMo;
  try {
    if (pose.computePose(vpPose::VIRTUAL_VS, refined)) cMo = refined;
  } catch (const vpException&) {
    // VVS did not converge: the IPPE solution stands.
  }
}

}  // namespace

std::array<std::array<double, 3>, 4> markerCornersInMarkerFrame(double side_m) {
  const double h = side_m / 2.0;
  return {{{-h, h, 0.0}, {h, h, 0.0}, {h, -h, 0.0}, {-h, -h, 0.0}}};
}

double reprojectionErrorPx(const std::array<vpImagePoint, 4>& corners, double side_m,
                           const CameraModel& camera, const vpHomogeneousMatrix& cMo) {
  const auto object = markerCornersInMarkerFrame(side_m);
  double sum = 0.0;
  for (size_t i = 0; i < 4; ++i) {
    vpPoint p(object[i][0], object[i][1], object[i][2]);
    p.track(cMo);
    if (p.get_Z() <= 0.0) return std::numeric_limits<double>::infinity();
    const vpImagePoint q = normalizedToPixel(camera, p.get_x(), p.get_y());
    sum += vpImagePoint::sqrDistance(q, corners[i]);
  }
  return std::sqrt(sum / 4.0);
}

Result<MarkerPose> estimateMarkerPose(const std::array<vpImagePoint, 4>& corners, double side_m,
                                      const CameraModel& camera,
                                      const MarkerPoseParams& params) {
  if (!(side_m > 0.0)) return makeError("marker size must be positive");
  const auto object = markerCornersInMarkerFrame(side_m);
  std::array<std::array<double, 2>, 4> image{};
  for (size_t i = 0; i < 4; ++i) image[i] = pixelToNormalized(camera, corners[i]);

  // IPPE on normalized coordinates (identity camera matrix, distortion already removed),
  // in a frame P where the pose is far from a half turn: cv::Rodrigues, through which
  // solvePnPGeneric returns rotations, loses the axis of an exact 180° rotation, and a
  // marker seen head-on is exactly that in M (its z faces the camera's). P is M turned over
  // and spun by the quarter turns nearest the marker's in-image angle, so CTP ≈ identity.
  const double in_image_angle = std::atan2(corners[1].get_v() - corners[0].get_v(),
                                           corners[1].get_u() - corners[0].get_u());
  const double quarter_turns = std::round(in_image_angle / (M_PI / 2.0));
  const vpRotationMatrix mRp = vpRotationMatrix(vpRxyzVector(M_PI, 0.0, 0.0)) *
                               vpRotationMatrix(vpRxyzVector(0.0, 0.0, -quarter_turns * M_PI / 2.0));
  const vpHomogeneousMatrix pTm = vpHomogeneousMatrix(vpTranslationVector(), mRp).inverse();
  // IPPE_SQUARE wants its object points in this order, in P.
  const auto ippe_object = markerCornersInMarkerFrame(side_m);
  std::vector<cv::Point3d> object_cv;
  std::vector<cv::Point2d> image_cv;
  for (const auto& q : ippe_object) {
    const vpTranslationVector in_m = mRp * vpTranslationVector(q[0], q[1], q[2]);
    size_t nearest = 0;
    for (size_t i = 1; i < 4; ++i) {
      if (std::hypot(object[i][0] - in_m[0], object[i][1] - in_m[1]) <
          std::hypot(object[nearest][0] - in_m[0], object[nearest][1] - in_m[1]))
        nearest = i;
    }
    object_cv.emplace_back(q[0], q[1], q[2]);
    image_cv.emplace_back(image[nearest][0], image[nearest][1]);
  }
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  try {
    cv::solvePnPGeneric(object_cv, image_cv, cv::Matx33d::eye(), cv::noArray(), rvecs, tvecs,
                        false, cv::SOLVEPNP_IPPE_SQUARE);
  } catch (const cv::Exception&) {
    return makeError("degenerate marker corners: no planar pose");
  }
  if (rvecs.empty()) return makeError("degenerate marker corners: no planar pose");

  std::vector<std::pair<double, vpHomogeneousMatrix>> solutions;
  for (size_t k = 0; k < rvecs.size(); ++k) {
    const vpHomogeneousMatrix ippe = fromRodrigues(rvecs[k], tvecs[k]) * pTm;
    vpHomogeneousMatrix refined = ippe;
    refineByVirtualVisualServoing(object, image, params, refined);
    const double ippe_error = reprojectionErrorPx(corners, side_m, camera, ippe);
    const double refined_error = reprojectionErrorPx(corners, side_m, camera, refined);
    // VVS can wander off from a fronto-parallel start; never accept a worse pose.
    if (refined_error <= ippe_error) solutions.emplace_back(refined_error, refined);
    else solutions.emplace_back(ippe_error, ippe);
  }
  std::sort(solutions.begin(), solutions.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  if (!std::isfinite(solutions.front().first))
    return makeError("degenerate marker corners: pose behind the camera");

  MarkerPose result;
  result.cMo = solutions.front().second;
  result.reprojection_error_px = solutions.front().first;
  const auto& other = solutions.size() > 1 ? solutions[1] : solutions[0];
  result.alternative_cMo = other.second;
  result.alternative_error_px = other.first;
  result.ambiguous =
      solutions.size() > 1 &&
      (other.first <= params.ambiguity_ratio * result.reprojection_error_px ||
       other.first - result.reprojection_error_px <= params.ambiguity_margin_px);
  return result;
}

void addMarkerPoses(std::vector<MarkerDetection>& detections, double side_m,
                    const CameraModel& camera, const MarkerPoseParams& params) {
  for (MarkerDetection& d : detections) {
    const Result<MarkerPose> pose = estimateMarkerPose(d.corners, side_m, camera, params);
    if (!pose) {
      d.cMo.reset();
      continue;
    }
    d.cMo = pose->cMo;
    d.reprojection_error_px = pose->reprojection_error_px;
    d.ambiguous = pose->ambiguous;
  }
}

}  // namespace airground::perception
