#include "airground/calib/chessboard_scene.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <visp3/core/vpImageConvert.h>

namespace airground::calib {

namespace {

/// Bilinear interpolation of a per-grid-point field at grid coordinates (gx, gy), clamped to
/// the grid so that the field is continuous everywhere.
cv::Point2d interpolateGrid(const std::vector<cv::Point2d>& field, cv::Size grid, double gx, double gy) {
  gx = std::clamp(gx, 0.0, grid.width - 1.0);
  gy = std::clamp(gy, 0.0, grid.height - 1.0);
  const int c0 = std::min(static_cast<int>(gx), grid.width - 2);
  const int r0 = std::min(static_cast<int>(gy), grid.height - 2);
  const double a = gx - c0, b = gy - r0;
  auto at = [&](int r, int c) { return field[static_cast<size_t>(r * grid.width + c)]; };
  return (1 - a) * (1 - b) * at(r0, c0) + a * (1 - b) * at(r0, c0 + 1) + (1 - a) * b * at(r0 + 1, c0) +
         a * b * at(r0 + 1, c0 + 1);
}

}  // namespace

Result<vpCameraParameters> renderableCamera(const PinholeCamera& camera) {
  for (int i = 1; i < 5; ++i) {
    if (camera.distortion[i] != 0.0) {
      return makeError("the dataset renderer draws ViSP's one-coefficient radial model: k2, p1, p2, k3 must be 0");
    }
  }
  if (camera.K(0, 1) != 0.0) return makeError("the dataset renderer draws cameras without skew");
  // ViSP's kud distorts exactly as OpenCV's k1 (u = u0 + px·x·(1 + k·r²)).
  return vpCameraParameters(camera.K(0, 0), camera.K(1, 1), camera.K(0, 2), camera.K(1, 2),
                            camera.distortion[0], 0.0);
}

Result<ChessboardScene> ChessboardScene::create(const PatternSpec& spec, const vpHomogeneousMatrix& iTo,
                                                const ChessboardSceneParams& params) {
  if (spec.kind != PatternKind::chessboard) {
    return makeError("--pattern: the dataset renderer draws chessboards (a printed grid of squares), not " +
                     patternKindName(spec.kind));
  }
  if (Status valid = validatePattern(spec); !valid) return valid.error();
  if (iTo[2][2] > -1.0 + 1e-9) return makeError("the chessboard must lie on the floor (its z axis along -z of I)");

  // The squares as a marker's cell grid: (cols+1) × (rows+1) squares, black where
  // (row + col) is even (OpenCV's layout), in an N × N grid (markers are square) padded white.
  const int squares_x = spec.cols + 1, squares_y = spec.rows + 1;
  const int n = std::max(squares_x, squares_y);
  render::SceneMarker board;
  board.cells = cv::Mat(n, n, CV_8UC1, cv::Scalar(255));
  for (int r = 0; r < squares_y; ++r) {
    for (int c = 0; c < squares_x; ++c) {
      if ((r + c) % 2 == 0) board.cells.at<unsigned char>(r, c) = 0;
    }
  }
  board.side_m = n * spec.square_m;
  board.margin_modules = params.paper_margin_squares;
  board.paper_grey = params.paper_grey;
  board.ink_grey = params.ink_grey;
  board.dictionary = "chessboard";
  // Marker frame M: origin at the grid's centre, x right, y up (row 0 at the top), z up.
  // O's origin is the first inner corner, x_O = x_M, y_O = −y_M, z_O = −z_M.
  const vpHomogeneousMatrix mTo(vpTranslationVector(-0.5 * board.side_m + spec.square_m,
                                                    0.5 * board.side_m - spec.square_m, 0.0),
                                vpRotationMatrix{1, 0, 0, 0, -1, 0, 0, 0, -1});
  const vpHomogeneousMatrix iTm = iTo * mTo.inverse();
  board.x = iTm[0][3];
  board.y = iTm[1][3];
  board.yaw = std::atan2(iTm[1][0], iTm[0][0]);

  render::Scene scene;
  const double reach = board.paperHalfSideM() * std::sqrt(2.0) + params.floor_margin_m;
  scene.floor.x_min = board.x - reach;
  scene.floor.x_max = board.x + reach;
  scene.floor.y_min = board.y - reach;
  scene.floor.y_max = board.y + reach;
  scene.floor.texel_m = spec.square_m / params.texels_per_square;
  scene.markers.push_back(board);
  // The truth is taken from the marker as placed, so that it is the drawn board exactly.
  const vpHomogeneousMatrix iTo_drawn = scene.markers.front().iTm() * mTo;
  return ChessboardScene(spec, iTo_drawn, render::SceneRenderer(std::move(scene), params.render));
}

std::vector<cv::Point2d> ChessboardScene::project(const vpHomogeneousMatrix& cTo,
                                                  const vpCameraParameters& camera) const {
  std::vector<cv::Point2d> pixels;
  for (const cv::Point3f& P : patternPoints(spec_)) {
    const vpColVector X = cTo * vpColVector(std::vector<double>{P.x, P.y, P.z, 1.0});
    cv::Point2d p(-1.0, -1.0);
    render::projectToPixel(camera, X[0], X[1], X[2], p.x, p.y);
    pixels.push_back(p);
  }
  return pixels;
}

cv::Mat ChessboardScene::render(const vpHomogeneousMatrix& cTo, const vpCameraParameters& camera, cv::Size size,
                                const render::Optics& optics,
                                const std::vector<cv::Point2d>& point_offsets_px) const {
  // The noise of Optics is added after the corner displacement, as a sensor adds it.
  render::Optics clean = optics;
  clean.noise_sigma = 0.0;
  const render::RenderedFrame frame = renderer_.render(iTo_ * cTo.inverse(), camera, static_cast<unsigned>(size.width),
                                                         static_cast<unsigned>(size.height), clean);
  cv::Mat image;
  vpImageConvert::convert(frame.image, image);
  if (image.channels() != 1) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  cv::Mat grey;
  image.convertTo(grey, CV_32F);

  if (!point_offsets_px.empty()) {
    // Output pixel p shows the rendered image at p − d(p), where d is the offset field over
    // the board: every corner c moves to c + d(c). d at p is looked up through p's ray on the
    // board plane (two fixed-point steps, d being small and smooth).
    const cv::Matx33d H(cTo[0][0], cTo[0][1], cTo[0][3], cTo[1][0], cTo[1][1], cTo[1][3], cTo[2][0], cTo[2][1],
                        cTo[2][3]);
    const cv::Matx33d Hinv = H.inv();
    const cv::Size grid = patternGridSize(spec_);
    auto field = [&](double u, double v) {
      double x, y;
      render::pixelToRay(camera, u, v, x, y);
      const cv::Vec3d X = Hinv * cv::Vec3d(x, y, 1.0);
      if (X[2] <= 0.0) return cv::Point2d(0.0, 0.0);
      return interpolateGrid(point_offsets_px, grid, X[0] / X[2] / spec_.square_m, X[1] / X[2] / spec_.square_m);
    };
    cv::Mat map_x(size, CV_32FC1), map_y(size, CV_32FC1);
    for (int v = 0; v < size.height; ++v) {
      float* mx = map_x.ptr<float>(v);
      float* my = map_y.ptr<float>(v);
      for (int u = 0; u < size.width; ++u) {
        cv::Point2d d = field(u, v);
        d = field(u - d.x, v - d.y);
        mx[u] = static_cast<float>(u - d.x);
        my[u] = static_cast<float>(v - d.y);
      }
    }
    cv::Mat warped;
    cv::remap(grey, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    grey = warped;
  }
  if (optics.noise_sigma > 0.0) {
    cv::Mat noise(grey.size(), CV_32F);
    cv::RNG rng(optics.seed ? optics.seed : 0x9E3779B97F4A7C15ULL);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, optics.noise_sigma);
    grey += noise;
  }
  cv::Mat out;
  grey.convertTo(out, CV_8U);  // rounds and saturates
  return out;
}

}  // namespace airground::calib
