#pragma once
// CameraRays: the undistorted ray of every pixel of one camera, computed once and reused for
// every frame of that camera. Internal to the renderer.

#include <algorithm>
#include <cmath>
#include <vector>

#include <visp3/core/vpCameraParameters.h>

#include "airground/render/scene_renderer.h"

namespace airground::render {

/// The rays of every pixel of one camera, computed once.
struct CameraRays {
  double px = 0, py = 0, u0 = 0, v0 = 0, kud = 0;
  int model = -1;
  unsigned width = 0, height = 0;
  std::vector<float> x, y;    // undistorted normalised coordinates per pixel
  std::vector<float> jx, jy;  // |dx/du|, |dy/dv|: the pixel's size in normalised units
  // One pixel's step in (x, y) along u and along v, from the next pixel's ray (the previous
  // one's at the last column or row): the sub-pixel ray offsets of a locally linear camera.
  std::vector<float> xu, yu, xv, yv;
  // x, y, jx, jy again at every knot_step-th pixel of each row (the last column for the
  // knots past it), knots_per_row per row: the floor pass's mip-level knots, contiguous.
  // A multiple of 8, so that the floor pass computes every knot 8 at a time.
  static constexpr unsigned knot_step = 8;
  unsigned knots_per_row = 0;
  std::vector<float> knot_x, knot_y, knot_jx, knot_jy;

  /// Whether the rays bend (kud distortion): image lines are then not straight in space.
  bool distorted() const {
    return kud != 0.0 && model == static_cast<int>(vpCameraParameters::perspectiveProjWithDistortion);
  }

  bool matches(const vpCameraParameters& cam, unsigned w, unsigned h) const {
    return w == width && h == height && cam.get_px() == px && cam.get_py() == py &&
           cam.get_u0() == u0 && cam.get_v0() == v0 && cam.get_kud() == kud &&
           static_cast<int>(cam.get_projModel()) == model;
  }

  CameraRays(const vpCameraParameters& cam, unsigned w, unsigned h)
      : px(cam.get_px()), py(cam.get_py()), u0(cam.get_u0()), v0(cam.get_v0()),
        kud(cam.get_kud()), model(static_cast<int>(cam.get_projModel())), width(w), height(h) {
    x.resize(w * h);
    y.resize(w * h);
    jx.resize(w * h);
    jy.resize(w * h);
    for (unsigned r = 0; r < h; ++r)
      for (unsigned c = 0; c < w; ++c) {
        double xx, yy, xr, yr, xd, yd;
        pixelToRay(cam, c, r, xx, yy);
        pixelToRay(cam, c + 0.5, r, xr, yr);
        pixelToRay(cam, c, r + 0.5, xd, yd);
        const std::size_t i = r * w + c;
        x[i] = static_cast<float>(xx);
        y[i] = static_cast<float>(yy);
        jx[i] = static_cast<float>(2.0 * std::hypot(xr - xx, yr - yy));
        jy[i] = static_cast<float>(2.0 * std::hypot(xd - xx, yd - yy));
      }
    xu.resize(w * h);
    yu.resize(w * h);
    xv.resize(w * h);
    yv.resize(w * h);
    for (unsigned r = 0; r < h; ++r)
      for (unsigned c = 0; c < w; ++c) {
        const std::size_t i = r * w + c;
        const std::size_t right = c + 1 < w ? i + 1 : i - 1, down = r + 1 < h ? i + w : i - w;
        const float su = c + 1 < w ? 1.0f : -1.0f, sv = r + 1 < h ? 1.0f : -1.0f;
        xu[i] = (x[right] - x[i]) * su;
        yu[i] = (y[right] - y[i]) * su;
        xv[i] = (x[down] - x[i]) * sv;
        yv[i] = (y[down] - y[i]) * sv;
      }
    knots_per_row = (w / knot_step + 2 + 7) / 8 * 8;
    for (unsigned r = 0; r < h; ++r)
      for (unsigned j = 0; j < knots_per_row; ++j) {
        const std::size_t i = static_cast<std::size_t>(r) * w + std::min(j * knot_step, w - 1);
        knot_x.push_back(x[i]);
        knot_y.push_back(y[i]);
        knot_jx.push_back(jx[i]);
        knot_jy.push_back(jy[i]);
      }
  }
};

}  // namespace airground::render
