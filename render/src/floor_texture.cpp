#include "floor_texture.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace airground::render {
namespace {

constexpr int kMaxLevels = 9;
constexpr int kDrawShift = 4;  // sub-pixel bits of cv:: drawing calls
constexpr double kDrawScale = 1 << kDrawShift;

cv::Point toFixed(double u, double v) {
  return {static_cast<int>(std::lround(u * kDrawScale)),
          static_cast<int>(std::lround(v * kDrawScale))};
}

/// Adds value-noise octaves: random grids of spacing octave.size_m, summed coarse to fine
/// (each partial sum cubic-upsampled onto the next grid), the total linearly upsampled to
/// the texture. Octaves finer than two texels are skipped.
void addNoiseOctaves(const Floor& floor, cv::Mat& tex) {
  std::vector<Floor::Octave> octaves;
  for (const Floor::Octave& o : floor.octaves)
    if (o.size_m >= 2.0 * floor.texel_m && o.amplitude != 0.0) octaves.push_back(o);
  if (octaves.empty()) return;
  std::sort(octaves.begin(), octaves.end(),
            [](const Floor::Octave& a, const Floor::Octave& b) { return a.size_m > b.size_m; });
  const double width_m = tex.cols * floor.texel_m, height_m = tex.rows * floor.texel_m;
  cv::RNG rng(floor.seed ? floor.seed : 1);  // explicit generator, seeded by the scene
  cv::Mat sum;
  for (const Floor::Octave& o : octaves) {
    const cv::Size grid(static_cast<int>(std::ceil(width_m / o.size_m)) + 1,
                        static_cast<int>(std::ceil(height_m / o.size_m)) + 1);
    cv::Mat noise(grid, CV_32F);
    rng.fill(noise, cv::RNG::UNIFORM, -o.amplitude, o.amplitude);
    if (!sum.empty()) {
      cv::Mat up;
      cv::resize(sum, up, grid, 0, 0, cv::INTER_CUBIC);
      noise += up;
    }
    sum = noise;
  }
  cv::Mat up;
  cv::resize(sum, up, tex.size(), 0, 0, cv::INTER_LINEAR);
  tex += up;
}

/// Blends a grey over tex where an anti-aliased 8-bit coverage mask is set.
void blendMask(cv::Mat& tex, const cv::Mat& mask, const cv::Rect& roi, double grey) {
  for (int r = 0; r < roi.height; ++r) {
    const unsigned char* m = mask.ptr<unsigned char>(r);
    float* t = tex.ptr<float>(roi.y + r) + roi.x;
    for (int c = 0; c < roi.width; ++c) {
      if (!m[c]) continue;
      const float a = m[c] / 255.0f;
      t[c] = t[c] * (1.0f - a) + static_cast<float>(grey) * a;
    }
  }
}

void drawBlobs(const Scene& scene, cv::Mat& tex) {
  const Floor& f = scene.floor;
  for (const DistractorBlob& b : scene.blobs) {
    const double cu = (b.x - f.x_min) / f.texel_m - 0.5, cv_ = (b.y - f.y_min) / f.texel_m - 0.5;
    const double ra = b.radius_a / f.texel_m, rb = b.radius_b / f.texel_m;
    const int half = static_cast<int>(std::ceil(std::max(ra, rb))) + 2;
    cv::Rect roi(static_cast<int>(cu) - half, static_cast<int>(cv_) - half, 2 * half + 1,
                 2 * half + 1);
    roi &= cv::Rect(0, 0, tex.cols, tex.rows);
    if (roi.empty()) continue;
    cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U);
    cv::ellipse(mask, toFixed(cu - roi.x, cv_ - roi.y),
                cv::Size(static_cast<int>(ra * kDrawScale), static_cast<int>(rb * kDrawScale)),
                b.angle * 180.0 / CV_PI, 0, 360, cv::Scalar(255), cv::FILLED, cv::LINE_AA,
                kDrawShift);
    blendMask(tex, mask, roi, b.grey);
  }
}

/// The marker's paper in its own frame at px_per_module pixels per module: the black square
/// starts at an integer pixel so that cell edges fall exactly on pixel edges.
struct PaperCanvas {
  cv::Mat grey;          // CV_32F
  double origin = 0.0;   // canvas pixels from the paper's left/top edge to the square's
  double px_m = 0.0;     // metres per canvas pixel
};

PaperCanvas makePaperCanvas(const SceneMarker& m, double texel_m) {
  const double module = m.moduleM();
  const int ppm = std::max(16, static_cast<int>(std::ceil(4.0 * module / texel_m)));
  PaperCanvas canvas;
  canvas.px_m = module / ppm;
  const int margin_px = static_cast<int>(std::ceil(m.margin_modules * ppm)) + 1;
  canvas.origin = margin_px;
  const int n = m.cells.cols;
  const int size = n * ppm + 2 * margin_px;
  canvas.grey = cv::Mat(size, size, CV_32F, cv::Scalar(m.paper_grey));
  for (int r = 0; r < m.cells.rows; ++r)
    for (int c = 0; c < n; ++c) {
      const float g = m.cells.at<unsigned char>(r, c) > 127 ? static_cast<float>(m.paper_grey)
                                                            : static_cast<float>(m.ink_grey);
      canvas.grey(cv::Rect(margin_px + c * ppm, margin_px + r * ppm, ppm, ppm)).setTo(g);
    }
  for (const MarginStroke& s : m.strokes) {
    std::vector<cv::Point> pts;
    for (const cv::Point2d& p : s.points) {
      // Marker frame (x right, y up, origin at centre) to canvas pixel coordinates.
      const double cu = margin_px + (p.x / m.side_m + 0.5) * n * ppm - 0.5;
      const double cv_ = margin_px + (0.5 - p.y / m.side_m) * n * ppm - 0.5;
      pts.push_back(toFixed(cu, cv_));
    }
    cv::Mat mask = cv::Mat::zeros(canvas.grey.size(), CV_8U);
    const int thickness = std::max(1, static_cast<int>(std::lround(s.thickness_m / canvas.px_m)));
    cv::polylines(mask, std::vector<std::vector<cv::Point>>{pts}, false, cv::Scalar(255),
                  thickness, cv::LINE_AA, kDrawShift);
    blendMask(canvas.grey, mask, cv::Rect(0, 0, size, size), s.grey);
  }
  return canvas;
}

float sampleCanvas(const cv::Mat& g, double cu, double cv_) {
  const int last = g.cols - 1;
  cu = std::clamp(cu, 0.0, static_cast<double>(last));
  cv_ = std::clamp(cv_, 0.0, static_cast<double>(last));
  const int c0 = std::min(static_cast<int>(cu), last - 1), r0 = std::min(static_cast<int>(cv_), last - 1);
  const float fu = static_cast<float>(cu - c0), fv = static_cast<float>(cv_ - r0);
  const float* a = g.ptr<float>(r0) + c0;
  const float* b = g.ptr<float>(r0 + 1) + c0;
  return (a[0] * (1 - fu) + a[1] * fu) * (1 - fv) + (b[0] * (1 - fu) + b[1] * fu) * fv;
}

/// Paints a marker's paper into the texture, 4×4 samples per texel (area coverage at the
/// paper's edge, where samples off the paper keep the floor).
void drawMarker(const Floor& f, const SceneMarker& m, cv::Mat& tex) {
  const PaperCanvas canvas = makePaperCanvas(m, f.texel_m);
  const double half = m.paperHalfSideM();
  const double reach = half * std::sqrt(2.0) / f.texel_m + 2;
  const double cu = (m.x - f.x_min) / f.texel_m, cv_ = (m.y - f.y_min) / f.texel_m;
  cv::Rect roi(static_cast<int>(cu - reach), static_cast<int>(cv_ - reach),
               static_cast<int>(2 * reach) + 2, static_cast<int>(2 * reach) + 2);
  roi &= cv::Rect(0, 0, tex.cols, tex.rows);
  const double cs = std::cos(m.yaw), sn = std::sin(m.yaw);
  const double inv_px = 1.0 / canvas.px_m;
  const double square_px = m.side_m * inv_px;
  constexpr int kSub = 4;
  for (int r = roi.y; r < roi.y + roi.height; ++r) {
    float* t = tex.ptr<float>(r);
    for (int c = roi.x; c < roi.x + roi.width; ++c) {
      double sum = 0.0;
      int on_paper = 0;
      for (int sr = 0; sr < kSub; ++sr)
        for (int sc = 0; sc < kSub; ++sc) {
          const double x = f.x_min + (c + (sc + 0.5) / kSub) * f.texel_m - m.x;
          const double y = f.y_min + (r + (sr + 0.5) / kSub) * f.texel_m - m.y;
          const double xm = cs * x + sn * y, ym = -sn * x + cs * y;  // I to M (yaw only)
          if (std::abs(xm) > half || std::abs(ym) > half) continue;
          ++on_paper;
          // Canvas pixel coordinates with pixel centres at integers.
          const double pu = canvas.origin + (xm / m.side_m + 0.5) * square_px - 0.5;
          const double pv = canvas.origin + (0.5 - ym / m.side_m) * square_px - 0.5;
          sum += sampleCanvas(canvas.grey, pu, pv);
        }
      if (!on_paper) continue;
      const double n = kSub * kSub;
      t[c] = static_cast<float>((sum + t[c] * (n - on_paper)) / n);
    }
  }
}

/// Convex hull of a prism's footprint pushed along the light to its bottom and top heights.
std::vector<cv::Point2f> castShadow(const Obstacle& o, const Light& light) {
  const double dz = std::min(-1e-3, light.direction.z);
  const cv::Point2d k(light.direction.x / -dz, light.direction.y / -dz);
  std::vector<cv::Point2f> pts;
  for (const cv::Point2d& p : o.footprint) {
    pts.emplace_back(p + k * o.z_bottom);
    pts.emplace_back(p + k * o.z_top);
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(pts, hull);
  return hull;
}

}  // namespace

FloorTexture::FloorTexture(const Scene& scene) {
  const Floor& f = scene.floor;
  x0_ = f.x_min;
  y0_ = f.y_min;
  texel_ = f.texel_m;
  outside_ = static_cast<float>(f.outside_grey);
  int w = std::max(8, static_cast<int>(std::ceil((f.x_max - f.x_min) / f.texel_m)));
  int h = std::max(8, static_cast<int>(std::ceil((f.y_max - f.y_min) / f.texel_m)));
  int n_levels = 1;
  while (n_levels < kMaxLevels && std::min(w, h) >> n_levels >= 4) ++n_levels;
  const int align = 1 << (n_levels - 1);
  w = (w + align - 1) / align * align;
  h = (h + align - 1) / align * align;

  cv::Mat tex(h, w, CV_32F, cv::Scalar(f.base_grey));
  addNoiseOctaves(f, tex);
  drawBlobs(scene, tex);
  // A marker that is not flat is a plane of its own (the renderer's MarkerPlane).
  for (const SceneMarker& m : scene.markers)
    if (m.flat()) drawMarker(f, m, tex);

  // Shadows on a coarse grid (their edges are soft), then multiplied into the texture.
  std::vector<std::pair<std::vector<cv::Point2f>, std::pair<double, double>>> shadows;
  for (const ShadowPatch& s : scene.shadows) {
    std::vector<cv::Point2f> poly;
    std::vector<cv::Point> ell;
    cv::ellipse2Poly(cv::Point(0, 0), cv::Size(1000, 1000), 0, 0, 360, 5, ell);
    for (const cv::Point& p : ell) {
      const double a = p.x / 1000.0 * s.radius_a, b = p.y / 1000.0 * s.radius_b;
      poly.emplace_back(static_cast<float>(s.x + a * std::cos(s.angle) - b * std::sin(s.angle)),
                        static_cast<float>(s.y + a * std::sin(s.angle) + b * std::cos(s.angle)));
    }
    shadows.push_back({poly, {s.darkness, s.softness_m}});
  }
  if (scene.light.obstacles_cast_shadows)
    for (const Obstacle& o : scene.obstacles)
      shadows.push_back({castShadow(o, scene.light),
                         {scene.light.shadow_darkness, scene.light.shadow_softness_m}});
  if (!shadows.empty()) {
    shadow_cell_ = std::max(f.texel_m, 0.004);
    const int sw = static_cast<int>(std::ceil(w * f.texel_m / shadow_cell_)) + 1;
    const int sh = static_cast<int>(std::ceil(h * f.texel_m / shadow_cell_)) + 1;
    shadow_ = cv::Mat(sh, sw, CV_32F, cv::Scalar(1.0f));
    for (const auto& [poly, dark_soft] : shadows) {
      cv::Mat mask = cv::Mat::zeros(sh, sw, CV_32F);
      std::vector<cv::Point> pts;
      for (const cv::Point2f& p : poly)
        pts.push_back(toFixed((p.x - x0_) / shadow_cell_ - 0.5, (p.y - y0_) / shadow_cell_ - 0.5));
      cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(1.0), cv::LINE_8,
                   kDrawShift);
      const double sigma = std::max(0.5, dark_soft.second / shadow_cell_);
      cv::GaussianBlur(mask, mask, cv::Size(0, 0), sigma);
      shadow_ = shadow_.mul(1.0 - dark_soft.first * mask);
    }
    for (int r = 0; r < h; ++r) {
      float* t = tex.ptr<float>(r);
      const double y = y0_ + (r + 0.5) * texel_;
      for (int c = 0; c < w; ++c) t[c] *= shadowFactor(x0_ + (c + 0.5) * texel_, y);
    }
  }

  std::vector<cv::Mat> levels;
  levels.emplace_back();
  tex.convertTo(levels.back(), CV_8U);  // rounds and saturates
  for (int l = 1; l < n_levels; ++l) {
    cv::Mat down;
    cv::resize(levels.back(), down, cv::Size(levels.back().cols / 2, levels.back().rows / 2),
               0, 0, cv::INTER_AREA);
    levels.push_back(down);
  }
  // Pair rows one cache line longer than their texels: the levels' widths are multiples of
  // a power of two, and rows a power of two apart would share the same few cache sets.
  auto pairStep = [](const cv::Mat& L) { return 2 * L.cols + 64; };
  std::size_t total = 0, pair_total = 0;
  for (const cv::Mat& l : levels) {
    total += l.total();
    pair_total += static_cast<std::size_t>(pairStep(l)) * l.rows;
  }
  storage_.resize(total);
  pair_storage_.assign(pair_total, 0);
  std::size_t offset = 0, pair_offset = 0;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const cv::Mat& L = levels[l];
    const int pair_step = pairStep(L);
    unsigned char* data = storage_.data() + offset;
    unsigned char* pairs = pair_storage_.data() + pair_offset;
    L.copyTo(cv::Mat(L.rows, L.cols, CV_8U, data));
    for (int r = 0; r + 1 < L.rows; ++r) {
      const unsigned char* a = L.ptr<unsigned char>(r);
      const unsigned char* b = L.ptr<unsigned char>(r + 1);
      unsigned char* p = pairs + std::size_t(r) * pair_step;
      for (int c = 0; c < L.cols; ++c) {
        p[2 * c] = a[c];
        p[2 * c + 1] = b[c];
      }
    }
    view_.push_back({data, L.cols, L.cols, L.rows, 1.0f / static_cast<float>(1 << l), pairs, pair_step});
    offset += L.total();
    pair_offset += static_cast<std::size_t>(pair_step) * L.rows;
  }
  top_level_ = static_cast<float>(view_.size() - 1);
}

float FloorTexture::shadowFactor(double x, double y) const {
  if (shadow_.empty()) return 1.0f;
  const double u = (x - x0_) / shadow_cell_ - 0.5, v = (y - y0_) / shadow_cell_ - 0.5;
  if (u < 0 || v < 0 || u >= shadow_.cols - 1 || v >= shadow_.rows - 1) return 1.0f;
  const int c = static_cast<int>(u), r = static_cast<int>(v);
  const float fu = static_cast<float>(u - c), fv = static_cast<float>(v - r);
  const float* a = shadow_.ptr<float>(r) + c;
  const float* b = shadow_.ptr<float>(r + 1) + c;
  return (a[0] * (1 - fu) + a[1] * fu) * (1 - fv) + (b[0] * (1 - fu) + b[1] * fu) * fv;
}

float FloorTexture::bilinearAtBorder(const Level& L, int c, int r, float fu, float fv) const {
  auto at = [&](int rr, int cc) {
    return (cc >= 0 && rr >= 0 && cc < L.cols && rr < L.rows)
               ? static_cast<float>(L.data[rr * L.step + cc])
               : outside_;
  };
  return (at(r, c) * (1 - fu) + at(r, c + 1) * fu) * (1 - fv) +
         (at(r + 1, c) * (1 - fu) + at(r + 1, c + 1) * fu) * fv;
}

}  // namespace airground::render
