#pragma once
// The floor of a Scene rasterised once into an 8-bit texture with mip levels (each level
// the 2×2 area average of the one below), sampled with a trilinear filter whose size
// follows the pixel footprint. Internal to the renderer.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>

#include "airground/render/scene.h"

namespace airground::render {

/// log2 of a positive float to about ±0.005 (exponent bits plus a quadratic in the
/// mantissa): chooses mip levels, where only smoothness and monotonicity matter.
inline float fastLog2(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int exponent = static_cast<int>((bits >> 23) & 255u) - 127;
  bits = (bits & 0x007FFFFFu) | 0x3F800000u;
  float m;
  std::memcpy(&m, &bits, sizeof m);
  return static_cast<float>(exponent) + (-0.34484843f * m + 2.02466578f) * m - 1.67487759f;
}

class FloorTexture {
public:
  explicit FloorTexture(const Scene& scene);
  // The level views point into storage_: movable (a vector keeps its buffer), not copyable.
  FloorTexture(const FloorTexture&) = delete;
  FloorTexture& operator=(const FloorTexture&) = delete;
  FloorTexture(FloorTexture&&) = default;
  FloorTexture& operator=(FloorTexture&&) = default;

  /// Grey at floor point (x, y) of I, filtered over about footprint_m metres; level_bias is
  /// added to the mip level (see RenderParams::mip_bias).
  float sample(double x, double y, double footprint_m, double level_bias) const {
    const float ft = static_cast<float>(footprint_m / texel_);
    return sampleTexels(static_cast<float>((x - x0_) / texel_), static_cast<float>((y - y0_) / texel_),
                        ft * ft, static_cast<float>(level_bias));
  }

  /// Same in texel units: (tx, ty) from the texture's corner in level-0 texels (not centres),
  /// footprint2 the squared footprint in level-0 texels.
  float sampleTexels(float tx, float ty, float footprint2, float level_bias) const {
    return sampleAtLevel(tx, ty, levelFor(footprint2, level_bias));
  }

  /// The mip level (fractional) for a squared footprint in level-0 texels.
  float levelFor(float footprint2, float level_bias) const {
    return 0.5f * fastLog2(std::max(footprint2, 1e-12f)) + level_bias;
  }

  /// Trilinear sample at a fractional mip level (clamped to the pyramid).
  float sampleAtLevel(float tx, float ty, float level) const {
    level = std::min(std::max(level, 0.0f), top_level_);
    const int l0 = static_cast<int>(level);
    const float f = level - static_cast<float>(l0);
    const float v0 = bilinear(l0, tx, ty);
    if (f <= 0.0f || l0 >= static_cast<int>(top_level_)) return v0;
    return v0 + (bilinear(l0 + 1, tx, ty) - v0) * f;
  }

  /// Factor (1 = lit) by which shadows darken the floor at (x, y).
  float shadowFactor(double x, double y) const;

  double originX() const { return x0_; }
  double originY() const { return y0_; }
  double texelM() const { return texel_; }

  /// One mip level: rows×cols grey texels, row-major with `step` bytes per row. Also as row
  /// pairs, for one 32-bit load per bilinear tap: byte 2c of pair row r is texel (r, c) and
  /// byte 2c + 1 texel (r + 1, c); rows − 1 pair rows, pair_step ≥ 2·cols bytes apart.
  struct Level {
    const unsigned char* data;
    int step, cols, rows;
    float scale;  // level texels per level-0 texel
    const unsigned char* pairs;
    int pair_step;
  };
  const Level& level(int l) const { return view_[l]; }
  float topLevel() const { return top_level_; }
  float outsideGrey() const { return outside_; }

private:

  float bilinear(int level, float tx, float ty) const {
    const Level& L = view_[level];
    const float u = tx * L.scale - 0.5f, v = ty * L.scale - 0.5f;
    // floor() by truncation (std::floor is a library call without SSE4.1).
    int c = static_cast<int>(u), r = static_cast<int>(v);
    c -= u < static_cast<float>(c);
    r -= v < static_cast<float>(r);
    const float fu = u - static_cast<float>(c), fv = v - static_cast<float>(r);
    if (c >= 0 && r >= 0 && c + 1 < L.cols && r + 1 < L.rows) {
      const unsigned char* a = L.data + r * L.step + c;
      const unsigned char* b = a + L.step;
      const float top = a[0] + (a[1] - a[0]) * fu, bottom = b[0] + (b[1] - b[0]) * fu;
      return top + (bottom - top) * fv;
    }
    return bilinearAtBorder(L, c, r, fu, fv);
  }
  float bilinearAtBorder(const Level& L, int c, int r, float fu, float fv) const;

  std::vector<unsigned char> storage_;  // every level, level 0 (texel_ m per texel) first
  std::vector<unsigned char> pair_storage_;  // the same as row pairs
  std::vector<Level> view_;
  float top_level_ = 0.0f;
  cv::Mat shadow_;               // CV_32F shadow factor on a coarse grid, empty if none
  double shadow_cell_ = 0.0;
  double x0_ = 0.0, y0_ = 0.0, texel_ = 0.001;
  float outside_ = 150.0f;
};

}  // namespace airground::render
