#include "airground/calib/pinhole_camera.h"

#include <opencv2/calib3d.hpp>

#include <visp3/core/vpThetaUVector.h>

namespace airground::calib {

cv::Point2d PinholeCamera::projectNormalized(const cv::Point2d& xy) const {
  const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3],
               k3 = distortion[4];
  const double x = xy.x, y = xy.y, r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return {K(0, 0) * xd + K(0, 1) * yd + K(0, 2), K(1, 1) * yd + K(1, 2)};
}

std::vector<cv::Point2d> PinholeCamera::project(const std::vector<cv::Point3f>& object_points,
                                                const vpHomogeneousMatrix& cTo) const {
  std::vector<cv::Point2d> pixels;
  pixels.reserve(object_points.size());
  for (const cv::Point3f& p : object_points) {
    const double X = cTo[0][0] * p.x + cTo[0][1] * p.y + cTo[0][2] * p.z + cTo[0][3];
    const double Y = cTo[1][0] * p.x + cTo[1][1] * p.y + cTo[1][2] * p.z + cTo[1][3];
    const double Z = cTo[2][0] * p.x + cTo[2][1] * p.y + cTo[2][2] * p.z + cTo[2][3];
    pixels.push_back(projectNormalized({X / Z, Y / Z}));
  }
  return pixels;
}

PinholeCamera pinholeFromVisp(const vpCameraParameters& cam, cv::Size image_size) {
  PinholeCamera camera;
  camera.K = cv::Matx33d(cam.get_px(), 0, cam.get_u0(), 0, cam.get_py(), cam.get_v0(), 0, 0, 1);
  // ViSP's u = u0 + px·x·(1 + kud·r²) is OpenCV's model with k1 = kud and nothing else.
  const bool distorted = cam.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion;
  camera.distortion = {distorted ? cam.get_kud() : 0.0, 0, 0, 0, 0};
  camera.image_size = image_size;
  return camera;
}

void poseToRvecTvec(const vpHomogeneousMatrix& cTo, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  const vpThetaUVector tu = cTo.getThetaUVector();
  rvec = {tu[0], tu[1], tu[2]};
  tvec = {cTo[0][3], cTo[1][3], cTo[2][3]};
}

vpHomogeneousMatrix poseFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  return vpHomogeneousMatrix(tvec[0], tvec[1], tvec[2], rvec[0], rvec[1], rvec[2]);
}

}  // namespace airground::calib
