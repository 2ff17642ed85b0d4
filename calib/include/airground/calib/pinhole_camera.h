#pragma once
// OpenCV's pinhole camera with its five-coefficient distortion (k1, k2, p1, p2, k3), the
// model cv::calibrateCamera estimates and the synthetic renderer draws with.

#include <opencv2/core.hpp>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vector>

namespace airground::calib {

struct PinholeCamera {
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Vec<double, 5> distortion{0, 0, 0, 0, 0};  ///< k1, k2, p1, p2, k3
  cv::Size image_size;

  /// Pixel of a point given in normalised undistorted coordinates (x/z, y/z).
  cv::Point2d projectNormalized(const cv::Point2d& xy) const;
  /// Pixels of object points seen from pose cTo (cv::projectPoints).
  std::vector<cv::Point2d> project(const std::vector<cv::Point3f>& object_points,
                                   const vpHomogeneousMatrix& cTo) const;
};

/// ViSP's model (px, py, u0, v0, kud) expressed in OpenCV's: same projection, k1 = kud.
PinholeCamera pinholeFromVisp(const vpCameraParameters& cam, cv::Size image_size);

/// Rodrigues vector and translation of a pose, and back (OpenCV's pose form).
void poseToRvecTvec(const vpHomogeneousMatrix& cTo, cv::Vec3d& rvec, cv::Vec3d& tvec);
vpHomogeneousMatrix poseFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec);

}  // namespace airground::calib
