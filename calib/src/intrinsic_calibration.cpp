#include "airground/calib/intrinsic_calibration.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

#include <visp3/core/vpException.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/vision/vpCalibration.h>

namespace airground::calib {

Result<CameraModelKind> parseCameraModelKind(const std::string& name) {
  if (name == "visp") return CameraModelKind::visp;
  if (name == "opencv") return CameraModelKind::opencv;
  return makeError("--model: '" + name + "' is not one of visp, opencv");
}

std::string cameraModelKindName(CameraModelKind kind) {
  return kind == CameraModelKind::visp ? "visp" : "opencv";
}

namespace {

double sumSquaredError(const CalibrationView& view, const PinholeCamera& camera,
                       const vpHomogeneousMatrix& cTo) {
  const std::vector<cv::Point2d> projected = camera.project(view.observation.object_points, cTo);
  double sum = 0.0;
  for (size_t k = 0; k < projected.size(); ++k) {
    const cv::Point2d e = projected[k] - cv::Point2d(view.observation.image_points[k]);
    sum += e.dot(e);
  }
  return sum;
}

/// The per-view point lists OpenCV's calibration functions take.
void splitViews(const std::vector<CalibrationView>& views,
                std::vector<std::vector<cv::Point3f>>& object_points,
                std::vector<std::vector<cv::Point2f>>& image_points) {
  for (const CalibrationView& view : views) {
    object_points.push_back(view.observation.object_points);
    image_points.push_back(view.observation.image_points);
  }
}

/// Per-view and global RMS, and outliers against the median view RMS.
void fillFits(const std::vector<CalibrationView>& views, const IntrinsicCalibrationParams& params,
              IntrinsicCalibration& result) {
  double total = 0.0;
  size_t points = 0;
  std::vector<double> rms;
  for (size_t v = 0; v < views.size(); ++v) {
    const double sse = sumSquaredError(views[v], result.camera, result.views[v].cTo);
    const size_t n = views[v].observation.image_points.size();
    result.views[v].name = views[v].name;
    result.views[v].rms_px = std::sqrt(sse / static_cast<double>(n));
    rms.push_back(result.views[v].rms_px);
    total += sse;
    points += n;
  }
  result.rms_px = std::sqrt(total / static_cast<double>(points));
  std::nth_element(rms.begin(), rms.begin() + static_cast<long>(rms.size() / 2), rms.end());
  const double median = rms[rms.size() / 2];
  for (ViewFit& fit : result.views) fit.outlier = fit.rms_px > params.outlier_ratio * median;
}

Result<IntrinsicCalibration> calibrateOpenCv(const std::vector<CalibrationView>& views,
                                             cv::Size image_size,
                                             const IntrinsicCalibrationParams& params) {
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  splitViews(views, object_points, image_points);
  cv::Mat K, D, std_intrinsics, std_extrinsics, per_view;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::calibrateCamera(object_points, image_points, image_size, K, D, rvecs, tvecs, std_intrinsics,
                        std_extrinsics, per_view, params.opencv_flags,
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                         params.opencv_max_iterations, params.opencv_epsilon));
  } catch (const cv::Exception& e) {
    return makeError("cv::calibrateCamera failed: " + e.msg);
  }
  IntrinsicCalibration result;
  result.model = CameraModelKind::opencv;
  result.camera.K = cv::Matx33d(K);
  for (int i = 0; i < 5; ++i) result.camera.distortion[i] = D.at<double>(i);
  result.camera.image_size = image_size;
  result.views.resize(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    result.views[v].cTo = poseFromRvecTvec(cv::Vec3d(rvecs[v]), cv::Vec3d(tvecs[v]));
  }
  const char* names[] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
  const double values[] = {result.camera.K(0, 0), result.camera.K(1, 1), result.camera.K(0, 2),
                           result.camera.K(1, 2), D.at<double>(0), D.at<double>(1),
                           D.at<double>(2), D.at<double>(3), D.at<double>(4)};
  for (int i = 0; i < 9; ++i) {
    result.parameters.push_back({names[i], values[i], std_intrinsics.at<double>(i)});
  }
  fillFits(views, params, result);
  return result;
}

/// Standard deviations of (px, py, u0, v0, kud) from the Gauss–Newton covariance
/// σ²(JᵀJ)⁻¹ of the reprojection residuals over intrinsics and every view's pose
/// (vpCalibration reports none); J by central differences.
std::vector<double> vispStdDeviations(const std::vector<CalibrationView>& views,
                                      const vpCameraParameters& cam,
                                      const std::vector<ViewFit>& fits, cv::Size image_size) {
  const int n_views = static_cast<int>(views.size());
  const int n = 5 + 6 * n_views;
  int m = 0;
  for (const CalibrationView& view : views) m += 2 * static_cast<int>(view.observation.image_points.size());

  const double intrinsics[5] = {cam.get_px(), cam.get_py(), cam.get_u0(), cam.get_v0(), cam.get_kud()};
  auto residuals = [&](const double* in, int view, const vpColVector& twist) {
    vpCameraParameters c(in[0], in[1], in[2], in[3], in[4], 0.0);
    const PinholeCamera pin = pinholeFromVisp(c, image_size);
    const vpHomogeneousMatrix cTo =
        vpHomogeneousMatrix(twist[0], twist[1], twist[2], twist[3], twist[4], twist[5]) * fits[static_cast<size_t>(view)].cTo;
    const auto projected = pin.project(views[static_cast<size_t>(view)].observation.object_points, cTo);
    std::vector<double> r;
    for (size_t k = 0; k < projected.size(); ++k) {
      r.push_back(projected[k].x - views[static_cast<size_t>(view)].observation.image_points[k].x);
      r.push_back(projected[k].y - views[static_cast<size_t>(view)].observation.image_points[k].y);
    }
    return r;
  };

  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  double sse = 0.0;
  int row = 0;
  for (int v = 0; v < n_views; ++v) {
    const vpColVector zero(6, 0.0);
    const std::vector<double> r0 = residuals(intrinsics, v, zero);
    for (double e : r0) sse += e * e;
    const int rows = static_cast<int>(r0.size());
    for (int p = 0; p < 5; ++p) {
      double plus[5], minus[5];
      std::copy(intrinsics, intrinsics + 5, plus);
      std::copy(intrinsics, intrinsics + 5, minus);
      const double h = p == 4 ? 1e-7 : 1e-4;
      plus[p] += h;
      minus[p] -= h;
      const auto rp = residuals(plus, v, zero), rm = residuals(minus, v, zero);
      for (int i = 0; i < rows; ++i) J(row + i, p) = (rp[static_cast<size_t>(i)] - rm[static_cast<size_t>(i)]) / (2 * h);
    }
    for (int p = 0; p < 6; ++p) {
      constexpr double h = 1e-7;
      vpColVector plus(6, 0.0), minus(6, 0.0);
      plus[static_cast<unsigned>(p)] = h;
      minus[static_cast<unsigned>(p)] = -h;
      const auto rp = residuals(intrinsics, v, plus), rm = residuals(intrinsics, v, minus);
      for (int i = 0; i < rows; ++i) J(row + i, 5 + 6 * v + p) = (rp[static_cast<size_t>(i)] - rm[static_cast<size_t>(i)]) / (2 * h);
    }
    row += rows;
  }
  const double sigma2 = sse / std::max(1, m - n);
  const Eigen::MatrixXd covariance = sigma2 * (J.transpose() * J).ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  std::vector<double> deviations;
  for (int p = 0; p < 5; ++p) deviations.push_back(std::sqrt(std::max(0.0, covariance(p, p))));
  return deviations;
}

Result<IntrinsicCalibration> calibrateVisp(const std::vector<CalibrationView>& views,
                                           cv::Size image_size,
                                           const IntrinsicCalibrationParams& params) {
  // Initial focal lengths and principal point from the views' homographies (Zhang).
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  splitViews(views, object_points, image_points);
  const cv::Matx33d K0 = cv::initCameraMatrix2D(object_points, image_points, image_size);
  vpCameraParameters cam(K0(0, 0), K0(1, 1), K0(0, 2), K0(1, 2));

  std::vector<vpCalibration> table;
  vpCalibration::setLambda(params.visp_gain);  // a ViSP static: set before every use
  try {
    for (const CalibrationView& view : views) {
      vpCalibration calibration;
      for (size_t k = 0; k < view.observation.image_points.size(); ++k) {
        const cv::Point3f& P = view.observation.object_points[k];
        vpImagePoint ip(view.observation.image_points[k].y, view.observation.image_points[k].x);
        calibration.addPoint(P.x, P.y, P.z, ip);
      }
      // computeCalibrationMulti estimates each view's initial pose itself (vpPose) from cam.
      table.push_back(calibration);
    }
    double visp_error = 0.0;
    if (vpCalibration::computeCalibrationMulti(vpCalibration::CALIB_VIRTUAL_VS_DIST, table, cam,
                                               visp_error, false) != EXIT_SUCCESS) {
      return makeError("vpCalibration::computeCalibrationMulti failed");
    }
  } catch (const vpException& e) {
    return makeError(std::string("vpCalibration failed: ") + e.getStringMessage());
  }
  IntrinsicCalibration result;
  result.model = CameraModelKind::visp;
  result.visp = cam;
  result.camera = pinholeFromVisp(cam, image_size);
  result.views.resize(views.size());
  for (size_t v = 0; v < views.size(); ++v) result.views[v].cTo = table[v].cMo_dist;
  fillFits(views, params, result);
  const std::vector<double> deviations = vispStdDeviations(views, cam, result.views, image_size);
  const char* names[] = {"px", "py", "u0", "v0", "kud"};
  const double values[] = {cam.get_px(), cam.get_py(), cam.get_u0(), cam.get_v0(), cam.get_kud()};
  for (int i = 0; i < 5; ++i) result.parameters.push_back({names[i], values[i], deviations[static_cast<size_t>(i)]});
  result.parameters.push_back({"kdu", cam.get_kdu(), 0.0});
  return result;
}

}  // namespace

Result<IntrinsicCalibration> calibrateIntrinsics(CameraModelKind model,
                                                 const std::vector<CalibrationView>& views,
                                                 cv::Size image_size,
                                                 const IntrinsicCalibrationParams& params) {
  if (static_cast<int>(views.size()) < params.min_views) {
    return makeError("fewer views than needed: the pattern was found in " +
                     std::to_string(views.size()) + " image(s), at least " +
                     std::to_string(params.min_views) + " are needed");
  }
  return model == CameraModelKind::visp ? calibrateVisp(views, image_size, params)
                                        : calibrateOpenCv(views, image_size, params);
}

std::vector<CalibrationView> withoutOutliers(const std::vector<CalibrationView>& views,
                                             const IntrinsicCalibration& calibration) {
  std::vector<CalibrationView> kept;
  for (size_t v = 0; v < views.size(); ++v) {
    if (!calibration.views[v].outlier) kept.push_back(views[v]);
  }
  return kept;
}

std::vector<std::string> uncoveredRegions(const std::vector<CalibrationView>& views,
                                          cv::Size image_size,
                                          const IntrinsicCalibrationParams& params) {
  const int cols = std::max(1, params.coverage_cols), rows = std::max(1, params.coverage_rows);
  std::vector<int> counts(static_cast<size_t>(cols * rows), 0);
  for (const CalibrationView& view : views) {
    for (const cv::Point2f& p : view.observation.image_points) {
      const int c = std::clamp(static_cast<int>(p.x * cols / image_size.width), 0, cols - 1);
      const int r = std::clamp(static_cast<int>(p.y * rows / image_size.height), 0, rows - 1);
      ++counts[static_cast<size_t>(r * cols + c)];
    }
  }
  static const char* kNames3x3[] = {"top-left", "top", "top-right", "left", "centre",
                                    "right", "bottom-left", "bottom", "bottom-right"};
  std::vector<std::string> empty;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (counts[static_cast<size_t>(r * cols + c)] > 0) continue;
      empty.push_back(cols == 3 && rows == 3 ? kNames3x3[r * 3 + c]
                                              : "row " + std::to_string(r) + " col " + std::to_string(c));
    }
  }
  return empty;
}

}  // namespace airground::calib
