#pragma once
// FloorPass: the floor of one rendered pose. Each pixel's n×n sub-pixel rays (offsets from
// the local ray Jacobian, i.e. the neighbouring pixels' rays) are intersected with the floor
// plane z = 0 and the texture is sampled there with a trilinear (mip) filter, each sub-sample
// over 1/n of the pixel footprint; the pixel is their mean.
//
// Two implementations of the same arithmetic: pixel() is the scalar reference, and on
// x86-64 CPUs with AVX2 render() computes 8 pixels at once with the same float
// operations in the same order (no FMA), falling back to pixel() for the groups it cannot
// take (a ray that misses the floor, a tap at the texture's border, a mip level change
// inside the group). tests/render checks that both give the same image. Internal to the
// renderer.

#include <vector>

#include <opencv2/core.hpp>

#include "camera_rays.h"
#include "floor_texture.h"

namespace airground::render {

class FloorPass {
public:
  /// The mip level is computed every kLevelStep pixels of a row (from the ray–plane
  /// Jacobian) and interpolated between: it varies slowly across the image.
  static constexpr unsigned kLevelStep = 8;

  /// iRc and centre: the camera's pose in I (centre above the floor, z > 0).
  FloorPass(const FloorTexture& texture, const CameraRays& rays, const cv::Matx33d& iRc,
            const cv::Vec3d& centre, int supersampling, float mip_bias);

  /// Renders rows [row_begin, row_end) of the floor into out (CV_32F, the rays' size);
  /// vectorised: use the AVX2 path when the CPU has it.
  void render(cv::Mat& out, bool vectorised, unsigned row_begin = 0, unsigned row_end = ~0u) const;

  /// Whether this CPU runs the vectorised path.
  static bool vectorisedAvailable();

private:
  struct Row {
    const float *x, *y;    // the rays of the row's pixels
    const float *xu, *yu;  // their steps along u and v (CameraRays)
    const float *xv, *yv;
    const float* knots;    // mip level at every kLevelStep-th pixel
  };

  /// The mip level of pixel c of row r, from the footprint of its ray on the floor.
  float levelAt(unsigned r, unsigned c) const;
  /// levelAt of every knot of row r (pixels j·kLevelStep, clamped to the last column) with
  /// AVX2, 8 at a time (knots8): the same float operations in the same order.
  void levels8(unsigned r, float* out) const;
  void knots8(unsigned r, unsigned j0, float* out) const;
  /// The reference: the grey of pixel c of a row.
  float pixel(const Row& row, unsigned c) const;
  /// Pixels [c0, c0 + 8·N) with AVX2, N groups of 8 side by side; false (nothing written)
  /// when a group needs pixel().
  template <int N>
  bool pixels8(const Row& row, unsigned c0, float* out) const;
  static constexpr int kGroups = 4;  // groups of 8 pixels per pixels8 call in a row's body

  const FloorTexture& texture_;
  const CameraRays& rays_;
  float r00_, r01_, r02_, r10_, r11_, r12_, r20_, r21_, r22_;
  float cx_, cy_;      // camera centre, texels from the texture's corner
  float h_texels_;     // camera height above the floor, texels
  int ss_;
  float inv_ss_, inv_ss2_, sub_level_;
  float bias_, outside_;
  bool indexable_;     // the texture is small enough for the vector path's 32-bit offsets
};

}  // namespace airground::render
