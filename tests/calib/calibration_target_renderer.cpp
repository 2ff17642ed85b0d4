#include "calibration_target_renderer.h"

#include <algorithm>
#include <cmath>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpThetaUVector.h>

namespace airground::calib {

cv::Mat drawCalibrationTarget(const PatternSpec& spec, int px_per_square,
                              cv::Matx23d& target_to_texture) {
  const int P = px_per_square;
  const double scale = P / spec.square_m;
  cv::Mat texture;
  // Texture pixel coordinates put the centre of pixel (0,0) at (0,0), so an edge at e
  // pixels from the texture border is at coordinate e - 0.5.
  double origin_px = 0.0;
  switch (spec.kind) {
    case PatternKind::chessboard: {
      // (cols+1) x (rows+1) squares inside a one-square white quiet zone; the first inner
      // corner (the origin of O) is two squares in from the texture border.
      texture = cv::Mat((spec.rows + 3) * P, (spec.cols + 3) * P, CV_8UC1, cv::Scalar(255));
      for (int i = 0; i <= spec.rows; ++i) {
        for (int j = 0; j <= spec.cols; ++j) {
          if ((i + j) % 2 == 0) texture(cv::Rect((j + 1) * P, (i + 1) * P, P, P)).setTo(0);
        }
      }
      origin_px = 2.0 * P - 0.5;
      break;
    }
    case PatternKind::circles: {
      texture = cv::Mat((spec.rows + 1) * P, (spec.cols + 1) * P, CV_8UC1, cv::Scalar(255));
      constexpr int shift = 4;  // sub-pixel circle centres
      const double f = 1 << shift;
      for (int r = 0; r < spec.rows; ++r) {
        for (int c = 0; c < spec.cols; ++c) {
          const cv::Point centre(static_cast<int>(std::lround(((c + 1) * P - 0.5) * f)),
                                 static_cast<int>(std::lround(((r + 1) * P - 0.5) * f)));
          cv::circle(texture, centre, static_cast<int>(std::lround(0.25 * P * f)), cv::Scalar(0),
                     cv::FILLED, cv::LINE_AA, shift);
        }
      }
      origin_px = P - 0.5;
      break;
    }
    case PatternKind::charuco: {
      cv::Mat board;
      makeCharucoBoard(spec)->draw(cv::Size(spec.cols * P, spec.rows * P), board, 0, 1);
      texture = cv::Mat((spec.rows + 2) * P, (spec.cols + 2) * P, CV_8UC1, cv::Scalar(255));
      board.copyTo(texture(cv::Rect(P, P, board.cols, board.rows)));
      origin_px = P - 0.5;
      break;
    }
  }
  target_to_texture = cv::Matx23d(scale, 0, origin_px, 0, scale, origin_px);
  return texture;
}

CalibrationTargetRenderer::CalibrationTargetRenderer(const PatternSpec& spec,
                                                     const PinholeCamera& camera,
                                                     const TargetRenderParams& params)
    : spec_(spec), camera_(camera), params_(params) {
  cv::Mat texture8 = drawCalibrationTarget(spec, params.texture_px_per_square, target_to_texture_);
  texture8.convertTo(texture_, CV_32F);

  const int S = std::max(1, params.supersampling);
  const int W = camera.image_size.width * S, H = camera.image_size.height * S;
  cv::Mat pixels(H * W, 1, CV_64FC2);
  for (int l = 0; l < H; ++l) {
    for (int k = 0; k < W; ++k) {
      // Sub-pixel centre in output pixel coordinates (pixel centres at integers).
      pixels.at<cv::Vec2d>(l * W + k) = {(k + 0.5) / S - 0.5, (l + 0.5) / S - 0.5};
    }
  }
  cv::undistortPoints(pixels, rays_, camera.K, camera.distortion, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-8));
  rays_ = rays_.reshape(2, H);
}

cv::Mat CalibrationTargetRenderer::render(const vpHomogeneousMatrix& cTo, std::mt19937_64& rng) const {
  // Rays (x, y, 1) meet the plane Z = 0 of O where (x, y, 1) ~ [r1 r2 t] (X, Y, 1).
  const cv::Matx33d H(cTo[0][0], cTo[0][1], cTo[0][3], cTo[1][0], cTo[1][1], cTo[1][3], cTo[2][0],
                      cTo[2][1], cTo[2][3]);
  const cv::Matx33d Hinv = H.inv();

  cv::Mat map_x(rays_.size(), CV_32FC1), map_y(rays_.size(), CV_32FC1);
  const cv::Matx23d& A = target_to_texture_;
  for (int l = 0; l < rays_.rows; ++l) {
    const cv::Vec2d* ray = rays_.ptr<cv::Vec2d>(l);
    float* mx = map_x.ptr<float>(l);
    float* my = map_y.ptr<float>(l);
    for (int k = 0; k < rays_.cols; ++k) {
      const cv::Vec3d X = Hinv * cv::Vec3d(ray[k][0], ray[k][1], 1.0);
      if (X[2] <= 0.0) {  // the ray meets the plane behind the camera
        mx[k] = my[k] = -1e6f;
        continue;
      }
      const double Xo = X[0] / X[2], Yo = X[1] / X[2];
      mx[k] = static_cast<float>(A(0, 0) * Xo + A(0, 1) * Yo + A(0, 2));
      my[k] = static_cast<float>(A(1, 0) * Xo + A(1, 1) * Yo + A(1, 2));
    }
  }
  cv::Mat fine, image;
  cv::remap(texture_, fine, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(params_.background));
  cv::resize(fine, image, camera_.image_size, 0, 0, cv::INTER_AREA);
  if (params_.blur_sigma_px > 0.0) cv::GaussianBlur(image, image, cv::Size(), params_.blur_sigma_px);
  if (params_.pixel_noise_std > 0.0) {
    std::normal_distribution<float> noise(0.0f, static_cast<float>(params_.pixel_noise_std));
    for (int r = 0; r < image.rows; ++r) {
      float* row = image.ptr<float>(r);
      for (int c = 0; c < image.cols; ++c) row[c] += noise(rng);
    }
  }
  cv::Mat out;
  image.convertTo(out, CV_8U);  // rounds and saturates
  return out;
}

}  // namespace airground::calib
