#pragma once
// A printed chessboard lying on the floor of a render::Scene, rendered through the dataset
// renderer (render::SceneRenderer, the renderer `airground dataset generate` uses), with
// its exact truth: the pattern points projected with the same camera model the renderer's
// rays come from (render::projectToPixel, ViSP's px py u0 v0 kud).
//
// Corner noise of known size is put into the images themselves: after rendering, the image
// is resampled through a smooth displacement field that moves every chessboard corner by
// exactly its offset (the field is interpolated bilinearly between the corners on the board).

#include <vector>

#include <opencv2/core.hpp>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/calib/calibration_pattern.h"
#include "airground/calib/pinhole_camera.h"
#include "airground/core/result.h"
#include "airground/render/scene_renderer.h"

namespace airground::calib {

/// The dataset renderer's defaults with 2 × 2 samples per pixel on the floor, which puts
/// edges within a few hundredths of a pixel of the projection on oblique views.
inline render::RenderParams supersampledRender() {
  render::RenderParams params;
  params.supersampling = 2;
  return params;
}

struct ChessboardSceneParams {
  /// Floor texels per chessboard square: the printed board is this sharp in the texture.
  int texels_per_square = 24;
  /// White paper around the black squares, in squares (the quiet zone the detector needs).
  double paper_margin_squares = 1.5;
  double paper_grey = 235.0;
  double ink_grey = 20.0;
  /// Floor seen around the paper, metres beyond the paper on every side.
  double floor_margin_m = 0.15;
  render::RenderParams render = supersampledRender();
};

class ChessboardScene {
public:
  /// spec must be a valid chessboard (validatePattern, kind chessboard). iTo is the board's
  /// pose in I; the board lies on the floor, so its z axis (into the board) must be −z_I.
  static Result<ChessboardScene> create(const PatternSpec& spec, const vpHomogeneousMatrix& iTo,
                                        const ChessboardSceneParams& params = {});

  /// The image of the board from pose cTo (board in camera frame) through camera `camera`;
  /// point_offsets_px, when not empty, holds one pixel offset per pattern point
  /// (patternPoints order) by which the image moves that point.
  cv::Mat render(const vpHomogeneousMatrix& cTo, const vpCameraParameters& camera, cv::Size size,
                 const render::Optics& optics,
                 const std::vector<cv::Point2d>& point_offsets_px = {}) const;

  /// The true pixel of every pattern point (no offsets); false where a point is behind the camera.
  std::vector<cv::Point2d> project(const vpHomogeneousMatrix& cTo, const vpCameraParameters& camera) const;

  const PatternSpec& pattern() const { return spec_; }
  const vpHomogeneousMatrix& iTo() const { return iTo_; }

private:
  ChessboardScene(PatternSpec spec, vpHomogeneousMatrix iTo, render::SceneRenderer renderer)
      : spec_(std::move(spec)), iTo_(iTo), renderer_(std::move(renderer)) {}
  PatternSpec spec_;
  vpHomogeneousMatrix iTo_;
  render::SceneRenderer renderer_;
};

/// ViSP's model (the renderer's) of a PinholeCamera with k1 only; errors for any other
/// OpenCV coefficient, which the dataset renderer does not draw.
Result<vpCameraParameters> renderableCamera(const PinholeCamera& camera);

}  // namespace airground::calib
