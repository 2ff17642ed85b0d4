#include "airground/perception/camera_model.h"

#include <vector>

#include <opencv2/calib3d.hpp>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>

namespace airground::perception {
namespace {

cv::Matx33d cameraMatrix(const vpCameraParameters& cam) {
  return {cam.get_px(), 0.0, cam.get_u0(), 0.0, cam.get_py(), cam.get_v0(), 0.0, 0.0, 1.0};
}

}  // namespace

CameraModel pinholeCamera(double px, double py, double u0, double v0, unsigned width,
                          unsigned height) {
  CameraModel camera;
  camera.intrinsics.initPersProjWithoutDistortion(px, py, u0, v0);
  camera.width = width;
  camera.height = height;
  return camera;
}

std::array<double, 2> pixelToNormalized(const CameraModel& camera, const vpImagePoint& pixel) {
  if (camera.opencv_distortion) {
    const std::vector<cv::Point2d> in{{pixel.get_u(), pixel.get_v()}};
    std::vector<cv::Point2d> out;
    // Iterative inverse of OpenCV's distortion; the criteria make it converge to 1e-10.
    cv::undistortPoints(in, out, cameraMatrix(camera.intrinsics), *camera.opencv_distortion,
                            cv::noArray(), cv::noArray(),
                            cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                             50, 1e-10));
    return {out[0].x, out[0].y};
  }
  double x = 0.0;
  double y = 0.0;
  vpPixelMeterConversion::convertPoint(camera.intrinsics, pixel, x, y);
  return {x, y};
}

vpImagePoint normalizedToPixel(const CameraModel& camera, double x, double y) {
  if (camera.opencv_distortion) {
    const std::vector<cv::Point3d> in{{x, y, 1.0}};
    std::vector<cv::Point2d> out;
    cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                      cameraMatrix(camera.intrinsics), *camera.opencv_distortion, out);
    return vpImagePoint(out[0].y, out[0].x);
  }
  vpImagePoint pixel;
  vpMeterPixelConversion::convertPoint(camera.intrinsics, x, y, pixel);
  return pixel;
}

}  // namespace airground::perception
