#include "floor_pass.h"

#include <algorithm>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define AIRGROUND_FLOOR_AVX2 1
#include <immintrin.h>
#endif

namespace airground::render {

FloorPass::FloorPass(const FloorTexture& texture, const CameraRays& rays, const cv::Matx33d& R,
                     const cv::Vec3d& C, int supersampling, float mip_bias)
    : texture_(texture), rays_(rays) {
  // Per-pose constants in float: texture coordinates are relative to the camera centre, in
  // texels, so float keeps ~1e-4 texel precision over the view.
  r00_ = static_cast<float>(R(0, 0)), r01_ = static_cast<float>(R(0, 1)), r02_ = static_cast<float>(R(0, 2));
  r10_ = static_cast<float>(R(1, 0)), r11_ = static_cast<float>(R(1, 1)), r12_ = static_cast<float>(R(1, 2));
  r20_ = static_cast<float>(R(2, 0)), r21_ = static_cast<float>(R(2, 1)), r22_ = static_cast<float>(R(2, 2));
  const double inv_texel = 1.0 / texture.texelM();
  cx_ = static_cast<float>((C[0] - texture.originX()) * inv_texel);
  cy_ = static_cast<float>((C[1] - texture.originY()) * inv_texel);
  h_texels_ = static_cast<float>(C[2] * inv_texel);
  ss_ = std::max(1, supersampling);
  inv_ss_ = 1.0f / static_cast<float>(ss_);
  inv_ss2_ = inv_ss_ * inv_ss_;
  sub_level_ = -fastLog2(static_cast<float>(ss_));  // each sub-sample: 1/ss footprint
  bias_ = mip_bias;
  outside_ = texture.outsideGrey();
  const FloorTexture::Level& finest = texture.level(0);  // the vector taps index it with int32
  indexable_ = static_cast<double>(finest.pair_step) * finest.rows < 2147483647.0;
}

float FloorPass::levelAt(unsigned r, unsigned c) const {
  const std::size_t i = static_cast<std::size_t>(r) * rays_.width + c;
  const float x = rays_.x[i], y = rays_.y[i];
  const float dx = r00_ * x + r01_ * y + r02_, dy = r10_ * x + r11_ * y + r12_;
  const float dz = r20_ * x + r21_ * y + r22_;
  if (dz >= -1e-6f) return 0.0f;
  const float inv_dz = 1.0f / dz;
  const float ti = -h_texels_ * inv_dz;  // ray length to the floor, in texels
  // Derivatives of the floor point along the ray's x and y, times the pixel's size in
  // normalised coordinates: the pixel's footprint on the floor.
  const float kx = r20_ * inv_dz, ky = r21_ * inv_dz;
  const float ax = r00_ - kx * dx, ay = r10_ - kx * dy, az = r20_ - kx * dz;
  const float bx = r01_ - ky * dx, by = r11_ - ky * dy, bz = r21_ - ky * dz;
  const float sa = ti * rays_.jx[i], sb = ti * rays_.jy[i];
  const float fa = sa * sa * (ax * ax + ay * ay + az * az);
  const float fb = sb * sb * (bx * bx + by * by + bz * bz);
  return texture_.levelFor(std::max(fa, fb), bias_);
}

float FloorPass::pixel(const Row& row, unsigned c) const {
  const float x = row.x[c], y = row.y[c];
  // Ray direction in I and its intersection with the floor z = 0.
  const float dx = r00_ * x + r01_ * y + r02_;
  const float dy = r10_ * x + r11_ * y + r12_;
  const float dz = r20_ * x + r21_ * y + r22_;
  if (dz >= -1e-6f) return outside_;  // the ray misses the floor
  const unsigned k = c / kLevelStep;
  const float f = static_cast<float>(c - k * kLevelStep) / static_cast<float>(kLevelStep);
  const float level = row.knots[k] + (row.knots[k + 1] - row.knots[k]) * f;
  if (ss_ == 1) {
    const float ti = -h_texels_ / dz;
    return texture_.sampleAtLevel(cx_ + ti * dx, cy_ + ti * dy, level);
  }
  // n×n sub-pixel samples, each filtered over its own (n× smaller) footprint; the sub-pixel
  // offsets follow the local ray Jacobian (neighbouring rays).
  const float xu = row.xu[c], yu = row.yu[c], xv = row.xv[c], yv = row.yv[c];
  float sum = 0.0f;
  for (int i = 0; i < ss_; ++i)
    for (int j = 0; j < ss_; ++j) {
      const float ou = (static_cast<float>(j) + 0.5f) * inv_ss_ - 0.5f;
      const float ov = (static_cast<float>(i) + 0.5f) * inv_ss_ - 0.5f;
      const float sx = x + ou * xu + ov * xv, sy = y + ou * yu + ov * yv;
      const float sdx = r00_ * sx + r01_ * sy + r02_, sdy = r10_ * sx + r11_ * sy + r12_;
      const float sdz = r20_ * sx + r21_ * sy + r22_;
      const float st = -h_texels_ / sdz;
      sum += texture_.sampleAtLevel(cx_ + st * sdx, cy_ + st * sdy, level + sub_level_);
    }
  return sum * inv_ss2_;
}

#ifdef AIRGROUND_FLOOR_AVX2

bool FloorPass::vectorisedAvailable() {
  return __builtin_cpu_supports("avx2");
}

namespace {

// Lambdas do not inherit a function's target: the vector helpers are functions.
#define AIRGROUND_AVX2 __attribute__((target("avx2")))

AIRGROUND_AVX2 inline __m256 set(float a) { return _mm256_set1_ps(a); }

/// (a·x + b·y) + c, in that order (the scalar code's rounding).
AIRGROUND_AVX2 inline __m256 madd3(float a, __m256 x, float b, __m256 y, float c) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(set(a), x), _mm256_mul_ps(set(b), y)), set(c));
}

/// The byte at bit `shift` of each 32-bit word, as a float.
AIRGROUND_AVX2 inline __m256 byteAt(__m256i word, int shift) {
  return _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(word, shift), _mm256_set1_epi32(0xFF)));
}

/// Bilinear taps of one mip level at N groups of 8 points (level-0 texel coordinates);
/// false when a tap falls outside the level (FloorTexture::bilinear's border case). The N
/// groups are independent chains of dependent operations, written side by side so that
/// the core overlaps their latencies (the gather's above all): 8 points at a time leaves
/// it waiting.
template <int N>
AIRGROUND_AVX2 inline bool bilinear8(const FloorTexture::Level& L, const __m256* tx, const __m256* ty,
                                     __m256* value) {
  const __m256 scale = _mm256_set1_ps(L.scale), half = _mm256_set1_ps(0.5f);
  const __m256i flip = _mm256_set1_epi32(INT32_MIN);
  __m256 u[N], v[N], uf[N], vf[N];
  __m256i c[N], r[N], outside = _mm256_setzero_si256();
  for (int k = 0; k < N; ++k) {
    u[k] = _mm256_sub_ps(_mm256_mul_ps(tx[k], scale), half);
    v[k] = _mm256_sub_ps(_mm256_mul_ps(ty[k], scale), half);
    uf[k] = _mm256_floor_ps(u[k]), vf[k] = _mm256_floor_ps(v[k]);
    c[k] = _mm256_cvttps_epi32(uf[k]), r[k] = _mm256_cvttps_epi32(vf[k]);  // NaN, huge: INT_MIN
    // 0 ≤ c ≤ cols − 2 and 0 ≤ r ≤ rows − 2, as (unsigned) c < cols − 1.
    const __m256i c_out = _mm256_cmpgt_epi32(_mm256_xor_si256(c[k], flip),
                                             _mm256_set1_epi32((L.cols - 2) ^ INT32_MIN));
    const __m256i r_out = _mm256_cmpgt_epi32(_mm256_xor_si256(r[k], flip),
                                             _mm256_set1_epi32((L.rows - 2) ^ INT32_MIN));
    outside = _mm256_or_si256(outside, _mm256_or_si256(c_out, r_out));
  }
  if (!_mm256_testz_si256(outside, outside)) return false;
  __m256i taps[N];
  for (int k = 0; k < N; ++k) {
    // One 32-bit load per tap from the row pairs: texels (r, c), (r + 1, c), (r, c + 1), (r + 1, c + 1).
    const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(r[k], _mm256_set1_epi32(L.pair_step)),
                                           _mm256_add_epi32(c[k], c[k]));
    taps[k] = _mm256_i32gather_epi32(reinterpret_cast<const int*>(L.pairs), index, 1);
  }
  for (int k = 0; k < N; ++k) {
    const __m256 fu = _mm256_sub_ps(u[k], uf[k]), fv = _mm256_sub_ps(v[k], vf[k]);
    const __m256 a0 = byteAt(taps[k], 0), b0 = byteAt(taps[k], 8), a1 = byteAt(taps[k], 16), b1 = byteAt(taps[k], 24);
    // As the scalar tap: a0 + (a1 − a0)·fu, each difference of two integers exact in float.
    const __m256 upper = _mm256_add_ps(a0, _mm256_mul_ps(_mm256_sub_ps(a1, a0), fu));
    const __m256 lower = _mm256_add_ps(b0, _mm256_mul_ps(_mm256_sub_ps(b1, b0), fu));
    value[k] = _mm256_add_ps(upper, _mm256_mul_ps(_mm256_sub_ps(lower, upper), fv));
  }
  return true;
}

/// FloorTexture::sampleAtLevel at N groups of 8 points whose levels share one integer part.
template <int N>
AIRGROUND_AVX2 inline bool trilinear8(const FloorTexture& texture, const __m256* tx, const __m256* ty,
                                      const __m256* level_in, __m256* value) {
  const float top = texture.topLevel();
  __m256 level[N];
  __m256i l0[N];
  for (int k = 0; k < N; ++k) {
    level[k] = _mm256_min_ps(_mm256_max_ps(level_in[k], _mm256_setzero_ps()), _mm256_set1_ps(top));
    l0[k] = _mm256_cvttps_epi32(level[k]);
  }
  const int first = _mm256_extract_epi32(l0[0], 0);
  for (int k = 0; k < N; ++k)
    if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(l0[k], _mm256_set1_epi32(first))) != -1) return false;
  __m256 v0[N];
  if (!bilinear8<N>(texture.level(first), tx, ty, v0)) return false;
  __m256 f[N];
  int blends = 0;
  for (int k = 0; k < N; ++k) {
    f[k] = _mm256_sub_ps(level[k], _mm256_cvtepi32_ps(l0[k]));
    blends |= _mm256_movemask_ps(_mm256_cmp_ps(f[k], _mm256_setzero_ps(), _CMP_GT_OQ));
  }
  if (static_cast<float>(first) >= top || blends == 0) {
    for (int k = 0; k < N; ++k) value[k] = v0[k];
    return true;
  }
  __m256 v1[N];
  if (!bilinear8<N>(texture.level(first + 1), tx, ty, v1)) return false;
  for (int k = 0; k < N; ++k)
    value[k] = _mm256_add_ps(v0[k], _mm256_mul_ps(_mm256_sub_ps(v1[k], v0[k]), f[k]));  // f = 0: exactly v0
  return true;
}

/// (a² + b²) + c².
AIRGROUND_AVX2 inline __m256 norm2(__m256 a, __m256 b, __m256 c) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a, a), _mm256_mul_ps(b, b)), _mm256_mul_ps(c, c));
}

/// fastLog2 on 8 floats, the same operations in the same order.
AIRGROUND_AVX2 inline __m256 fastLog2x8(__m256 x) {
  const __m256i bits = _mm256_castps_si256(x);
  const __m256i exponent = _mm256_sub_epi32(_mm256_and_si256(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(255)),
                                            _mm256_set1_epi32(127));
  const __m256 m = _mm256_castsi256_ps(_mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007FFFFF)),
                                                       _mm256_set1_epi32(0x3F800000)));
  // (e + (c2·m + c1)·m) − c0, as the scalar expression associates.
  const __m256 quadratic = _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(set(-0.34484843f), m), set(2.02466578f)), m);
  return _mm256_sub_ps(_mm256_add_ps(_mm256_cvtepi32_ps(exponent), quadratic), set(1.67487759f));
}

}  // namespace

AIRGROUND_AVX2 void FloorPass::levels8(unsigned r, float* out) const {
  for (unsigned j0 = 0; j0 + 8 <= rays_.knots_per_row; j0 += 8) knots8(r, j0, out + j0);
}

AIRGROUND_AVX2 inline void FloorPass::knots8(unsigned r, unsigned j0, float* out) const {
  // The knots j0 … j0 + 7: pixels j·kLevelStep of row r, the last column for those past it.
  const std::size_t k = static_cast<std::size_t>(r) * rays_.knots_per_row + j0;
  const __m256 x = _mm256_loadu_ps(rays_.knot_x.data() + k), y = _mm256_loadu_ps(rays_.knot_y.data() + k);
  const __m256 jx = _mm256_loadu_ps(rays_.knot_jx.data() + k), jy = _mm256_loadu_ps(rays_.knot_jy.data() + k);
  const __m256 dx = madd3(r00_, x, r01_, y, r02_);
  const __m256 dy = madd3(r10_, x, r11_, y, r12_);
  const __m256 dz = madd3(r20_, x, r21_, y, r22_);
  const __m256 misses = _mm256_cmp_ps(dz, set(-1e-6f), _CMP_GE_OQ);  // levelAt's 0
  const __m256 inv_dz = _mm256_div_ps(set(1.0f), dz);
  const __m256 ti = _mm256_mul_ps(set(-h_texels_), inv_dz);
  const __m256 kx = _mm256_mul_ps(set(r20_), inv_dz), ky = _mm256_mul_ps(set(r21_), inv_dz);
  const __m256 ax = _mm256_sub_ps(set(r00_), _mm256_mul_ps(kx, dx)), ay = _mm256_sub_ps(set(r10_), _mm256_mul_ps(kx, dy));
  const __m256 az = _mm256_sub_ps(set(r20_), _mm256_mul_ps(kx, dz));
  const __m256 bx = _mm256_sub_ps(set(r01_), _mm256_mul_ps(ky, dx)), by = _mm256_sub_ps(set(r11_), _mm256_mul_ps(ky, dy));
  const __m256 bz = _mm256_sub_ps(set(r21_), _mm256_mul_ps(ky, dz));
  const __m256 sa = _mm256_mul_ps(ti, jx), sb = _mm256_mul_ps(ti, jy);
  const __m256 fa = _mm256_mul_ps(_mm256_mul_ps(sa, sa), norm2(ax, ay, az));
  const __m256 fb = _mm256_mul_ps(_mm256_mul_ps(sb, sb), norm2(bx, by, bz));
  // std::max(fa, fb): fa unless fa < fb; then levelFor's floor at 1e-12 (std::max again).
  const __m256 f = _mm256_blendv_ps(fa, fb, _mm256_cmp_ps(fa, fb, _CMP_LT_OQ));
  const __m256 floored = _mm256_blendv_ps(f, set(1e-12f), _mm256_cmp_ps(f, set(1e-12f), _CMP_LT_OQ));
  const __m256 level = _mm256_add_ps(_mm256_mul_ps(set(0.5f), fastLog2x8(floored)), set(bias_));
  _mm256_storeu_ps(out, _mm256_blendv_ps(level, _mm256_setzero_ps(), misses));
}

template <int N>
AIRGROUND_AVX2 bool FloorPass::pixels8(const Row& row, unsigned c0, float* out) const {
  // c0 is a multiple of kLevelStep: each group shares one pair of level knots.
  const __m256 lane = _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f);
  const __m256 f = _mm256_div_ps(lane, set(static_cast<float>(kLevelStep)));
  const __m256 minus_h = set(-h_texels_);
  __m256 x[N], y[N], dx[N], dy[N], dz[N], level[N];
  int misses = 0;
  for (int k = 0; k < N; ++k) {
    x[k] = _mm256_loadu_ps(row.x + c0 + 8 * k), y[k] = _mm256_loadu_ps(row.y + c0 + 8 * k);
    dx[k] = madd3(r00_, x[k], r01_, y[k], r02_);
    dy[k] = madd3(r10_, x[k], r11_, y[k], r12_);
    dz[k] = madd3(r20_, x[k], r21_, y[k], r22_);
    misses |= _mm256_movemask_ps(_mm256_cmp_ps(dz[k], set(-1e-6f), _CMP_GE_OQ));
    const unsigned j = c0 / kLevelStep + k;
    level[k] = _mm256_add_ps(set(row.knots[j]), _mm256_mul_ps(set(row.knots[j + 1] - row.knots[j]), f));
  }
  if (misses != 0) return false;
  __m256 value[N];
  if (ss_ == 1) {
    __m256 tx[N], ty[N];
    for (int k = 0; k < N; ++k) {
      const __m256 ti = _mm256_div_ps(minus_h, dz[k]);
      tx[k] = _mm256_add_ps(set(cx_), _mm256_mul_ps(ti, dx[k]));
      ty[k] = _mm256_add_ps(set(cy_), _mm256_mul_ps(ti, dy[k]));
    }
    if (!trilinear8<N>(texture_, tx, ty, level, value)) return false;
    for (int k = 0; k < N; ++k) _mm256_storeu_ps(out + 8 * k, value[k]);
    return true;
  }
  // n×n sub-samples, the groups side by side in each; every group's sum in the scalar order.
  __m256 xu[N], yu[N], xv[N], yv[N], sub_level[N], sum[N];
  for (int k = 0; k < N; ++k) {
    xu[k] = _mm256_loadu_ps(row.xu + c0 + 8 * k), yu[k] = _mm256_loadu_ps(row.yu + c0 + 8 * k);
    xv[k] = _mm256_loadu_ps(row.xv + c0 + 8 * k), yv[k] = _mm256_loadu_ps(row.yv + c0 + 8 * k);
    sub_level[k] = _mm256_add_ps(level[k], set(sub_level_));
    sum[k] = _mm256_setzero_ps();
  }
  for (int i = 0; i < ss_; ++i)
    for (int j = 0; j < ss_; ++j) {
      const float ou = (static_cast<float>(j) + 0.5f) * inv_ss_ - 0.5f;
      const float ov = (static_cast<float>(i) + 0.5f) * inv_ss_ - 0.5f;
      __m256 tx[N], ty[N];
      for (int k = 0; k < N; ++k) {
        const __m256 sx = _mm256_add_ps(_mm256_add_ps(x[k], _mm256_mul_ps(set(ou), xu[k])), _mm256_mul_ps(set(ov), xv[k]));
        const __m256 sy = _mm256_add_ps(_mm256_add_ps(y[k], _mm256_mul_ps(set(ou), yu[k])), _mm256_mul_ps(set(ov), yv[k]));
        const __m256 sdx = madd3(r00_, sx, r01_, sy, r02_);
        const __m256 sdy = madd3(r10_, sx, r11_, sy, r12_);
        const __m256 sdz = madd3(r20_, sx, r21_, sy, r22_);
        const __m256 st = _mm256_div_ps(minus_h, sdz);
        tx[k] = _mm256_add_ps(set(cx_), _mm256_mul_ps(st, sdx));
        ty[k] = _mm256_add_ps(set(cy_), _mm256_mul_ps(st, sdy));
      }
      if (!trilinear8<N>(texture_, tx, ty, sub_level, value)) return false;
      for (int k = 0; k < N; ++k) sum[k] = _mm256_add_ps(sum[k], value[k]);
    }
  for (int k = 0; k < N; ++k) value[k] = _mm256_mul_ps(sum[k], set(inv_ss2_));
  for (int k = 0; k < N; ++k) _mm256_storeu_ps(out + 8 * k, value[k]);
  return true;
}

#else  // no vectorised path on this architecture: pixel() renders every group

bool FloorPass::vectorisedAvailable() { return false; }
template <int N>
bool FloorPass::pixels8(const Row&, unsigned, float*) const { return false; }
void FloorPass::levels8(unsigned, float*) const {}

#endif

// After the vector path: its templates are instantiated here, with their target.
void FloorPass::render(cv::Mat& out, bool vectorised, unsigned row_begin, unsigned row_end) const {
  const unsigned w = rays_.width, h = std::min(row_end, rays_.height);
  const bool vector = vectorised && indexable_ && vectorisedAvailable();
  static_assert(kLevelStep == CameraRays::knot_step, "the rays hold the knots' rays");
  std::vector<float> knots(rays_.knots_per_row);
  for (unsigned r = row_begin; r < h; ++r) {
    unsigned j = 0;
    if (vector) {
      levels8(r, knots.data());  // knots_per_row is a multiple of 8
      j = static_cast<unsigned>(knots.size());
    }
    for (; j < knots.size(); ++j) knots[j] = levelAt(r, std::min(j * kLevelStep, w - 1));
    const std::size_t i = static_cast<std::size_t>(r) * w;
    const Row row{rays_.x.data() + i,  rays_.y.data() + i,  rays_.xu.data() + i, rays_.yu.data() + i,
                  rays_.xv.data() + i, rays_.yv.data() + i, knots.data()};
    float* o = out.ptr<float>(static_cast<int>(r));
    unsigned c = 0;
    if (vector) {
      // Four groups at once, then one; a group the vector path cannot take goes to pixel().
      for (; c + kGroups * kLevelStep <= w; c += kGroups * kLevelStep)
        if (!pixels8<kGroups>(row, c, o + c))
          for (unsigned g = c; g < c + kGroups * kLevelStep; g += kLevelStep)
            if (!pixels8<1>(row, g, o + g))
              for (unsigned j = g; j < g + kLevelStep; ++j) o[j] = pixel(row, j);
      for (; c + kLevelStep <= w; c += kLevelStep)
        if (!pixels8<1>(row, c, o + c))
          for (unsigned j = c; j < c + kLevelStep; ++j) o[j] = pixel(row, j);
    }
    for (; c < w; ++c) o[c] = pixel(row, c);
  }
}

}  // namespace airground::render
