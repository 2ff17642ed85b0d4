#include "airground/render/synthetic_frames.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpTranslationVector.h>

#include "airground/render/lens_distortion.h"
#include "airground/render/marker_cells.h"

namespace airground::render {
namespace {

/// SplitMix64 finaliser: decorrelates the seeds of consecutive frames.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}
double uniform(std::mt19937_64& rng, const Range& r) {
  return r.max > r.min ? uniform(rng, r.min, r.max) : r.min;
}
bool chance(std::mt19937_64& rng, double p) { return p > 0.0 && uniform(rng, 0.0, 1.0) < p; }
int uniformInt(std::mt19937_64& rng, int a, int b) {
  return std::uniform_int_distribution<int>(a, std::max(a, b))(rng);
}

/// The floor point seen at pixel (u, v), or false when the ray misses the floor.
bool floorPointAt(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam, double u,
                  double v, double& X, double& Y) {
  double x, y;
  pixelToRay(cam, u, v, x, y);
  const vpColVector d = iTc.getRotationMatrix() * vpColVector{x, y, 1.0};
  const double cz = iTc[2][3];
  if (d[2] >= -1e-9 || cz <= 0.0) return false;
  const double t = -cz / d[2];
  X = iTc[0][3] + t * d[0];
  Y = iTc[1][3] + t * d[1];
  return true;
}

/// Whether a floor point projects inside the image shrunk by border pixels.
bool projectsInside(const vpHomogeneousMatrix& cTi, const vpCameraParameters& cam, unsigned w,
                    unsigned h, double X, double Y, double border) {
  const vpColVector p = cTi * vpColVector{X, Y, 0.0, 1.0};
  double u, v;
  if (!projectToPixel(cam, p[0], p[1], p[2], u, v)) return false;
  return u >= border && v >= border && u <= w - 1 - border && v <= h - 1 - border;
}

/// The preset's strokes of one marker: 1–3 (strokes_min–strokes_max) curves of paper Fig. 6.
std::vector<MarginStroke> makeStrokes(std::mt19937_64& rng, const PresetParams& p, double side,
                                      double module) {
  const int count = uniformInt(rng, p.strokes_min, p.strokes_max);
  MarginStrokeStyle style;
  style.margin_modules = p.margin_modules;
  style.thickness_modules = p.stroke_thickness_modules;
  style.corner_probability = p.stroke_corner_probability;
  style.two_sides_probability = p.stroke_two_sides_probability;
  return paperMarginStrokes(rng, count, side, module, style);
}

}  // namespace

std::vector<MarginStroke> paperMarginStrokes(std::mt19937_64& rng, int count, double side, double module,
                                             const MarginStrokeStyle& style) {
  // With the strokes preset's chances, some end on a corner of the border, and some run
  // along the margin from one side round the corner to the next.
  std::vector<MarginStroke> strokes;
  const double half = 0.5 * side, margin = style.margin_modules * module;
  for (int k = 0; k < count; ++k) {
    // Work on the right side (x = +half), then rotate to a random side. The draws of the
    // paper preset's strokes come in the same order as before the two kinds were added.
    const bool two_sides = chance(rng, style.two_sides_probability);
    const bool on_corner = !two_sides && chance(rng, style.corner_probability);
    cv::Point2d p0, p1, p2;
    if (two_sides) {
      // From the right side, out into the margin, round the corner (+half, +half) and back
      // onto the top side: it touches two sides of the square.
      const double inside = uniform(rng, 0.15, 0.5) * module;
      p0 = {half - inside, uniform(rng, 0.0, half - module)};
      p2 = {uniform(rng, 0.0, half - module), half - inside};
      p1 = {half + uniform(rng, 0.4, 1.0) * margin, half + uniform(rng, 0.4, 1.0) * margin};
    } else {
      double along = on_corner ? 0.0 : uniform(rng, -half + module, half - module);
      const double inside = uniform(rng, 0.15, 0.5) * module;  // starts within the border
      // On a corner: it starts at the corner itself and leaves along the side or diagonally.
      if (on_corner) along = half - inside;
      p0 = {half - inside, along};
      p2 = {half + margin + module, along + uniform(rng, -1.5, on_corner ? 2.5 : 1.5) * module};
      p1 = {half + 0.5 * margin, 0.5 * (p0.y + p2.y) + uniform(rng, -1.0, 1.0) * margin};
    }
    const double angle = uniformInt(rng, 0, 3) * CV_PI / 2;
    const double c = std::cos(angle), s = std::sin(angle);
    MarginStroke stroke;
    stroke.thickness_m = uniform(rng, style.thickness_modules) * module;
    stroke.grey = uniform(rng, 15.0, 50.0);
    constexpr int kSamples = 32;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = static_cast<double>(i) / kSamples;
      const cv::Point2d q = (1 - t) * (1 - t) * p0 + 2 * (1 - t) * t * p1 + t * t * p2;  // Bézier
      stroke.points.emplace_back(c * q.x - s * q.y, s * q.x + c * q.y);
    }
    strokes.push_back(std::move(stroke));
  }
  return strokes;
}


Result<Preset> parsePreset(const std::string& name) {
  if (name == "paper") return Preset::Paper;
  if (name == "stress") return Preset::Stress;
  if (name == "clean") return Preset::Clean;
  if (name == "oblique") return Preset::Oblique;
  if (name == "strokes") return Preset::Strokes;
  return makeError("unknown preset '" + name + "' (expected paper, stress, clean, oblique or strokes)");
}

std::string presetName(Preset preset) {
  switch (preset) {
    case Preset::Paper: return "paper";
    case Preset::Stress: return "stress";
    case Preset::Clean: return "clean";
    case Preset::Oblique: return "oblique";
    case Preset::Strokes: return "strokes";
  }
  return "paper";
}

PresetParams presetParams(Preset preset) {
  PresetParams p;  // the paper preset
  if (preset == Preset::Stress) {
    p.kud = 0.05;
    p.altitude_m = {0.6, 3.0};
    p.tilt_max_deg = 15.0;
    p.markers_max = 5;
    p.truncated_probability = 0.25;
    p.blobs_per_m2 = 40.0;
    p.shadow_probability = 0.5;
    p.occluder_probability = 0.3;
    p.obstacle_probability = 0.3;
    p.illumination_gradient = {0.0, 0.5};
    p.vignetting = {0.0, 0.3};
    p.blur_sigma_px = {0.3, 1.5};
    p.noise_sigma = {1.0, 8.0};
    p.motion_probability = 0.5;
    p.speed_mps = {0.2, 1.5};
  } else if (preset == Preset::Clean) {
    p.tilt_max_deg = 2.0;
    p.stroke_probability = 0.0;
    p.blobs_per_m2 = 0.0;
    p.blur_sigma_px = {0.4, 0.4};
    p.noise_sigma = {1.0, 1.0};
  } else if (preset == Preset::Oblique) {
    p.width = 640;
    p.height = 480;
    p.focal_px = 520.0;
    p.view_tilt_deg = {0.0, 70.0};
    p.view_distance_m = {0.3, 5.0};
    // 27-137 px a side seen head-on at f = 520 px (81-410 px at 1920x1080, f = 1560 px).
    p.marker_angular_side_deg = {3.0, 15.0};
    p.markers_max = 5;
    p.stroke_probability = 0.0;
    p.blobs_per_m2 = 10.0;
    p.texels_per_pixel = 2.0;
    p.blur_sigma_px = {0.4, 0.8};
    p.noise_sigma = {1.0, 3.0};
  } else if (preset == Preset::Strokes) {
    p.tilt_max_deg = 25.0;
    p.strokes_min = 1;
    p.strokes_max = 4;
    p.stroke_corner_probability = 0.35;
    p.stroke_two_sides_probability = 0.2;
  }
  return p;
}

vpCameraParameters presetCamera(const PresetParams& p) {
  const double u0 = 0.5 * (p.width - 1), v0 = 0.5 * (p.height - 1);
  // The renderer inverts kud exactly; kdu (what ViSP undistorts with) is fitted to that inverse.
  return cameraWithFittedKdu(p.focal_px, p.focal_px, u0, v0, p.kud, p.width, p.height);
}

RenderedFrame SyntheticFrame::render() const {
  return SceneRenderer(scene, render_params).render(iTc, cam, width, height, optics);
}

SyntheticFrameGenerator::SyntheticFrameGenerator(PresetParams params, std::uint64_t seed,
                                                 vpCameraParameters cam, int dictionary_size)
    : params_(std::move(params)), seed_(seed), cam_(cam), dictionary_size_(dictionary_size) {}

Result<SyntheticFrameGenerator> SyntheticFrameGenerator::create(PresetParams params,
                                                                std::uint64_t seed) {
  const vpCameraParameters cam = presetCamera(params);
  return create(std::move(params), seed, cam, params.width, params.height);
}

Result<SyntheticFrameGenerator> SyntheticFrameGenerator::create(PresetParams params,
                                                                std::uint64_t seed,
                                                                const vpCameraParameters& cam,
                                                                unsigned width, unsigned height) {
  auto size = arucoDictionarySize(params.dictionary);
  if (!size) return size.error();
  if (width < 16 || height < 16)
    return makeError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is too small");
  params.width = width;
  params.height = height;
  return SyntheticFrameGenerator(std::move(params), seed, cam, *size);
}

SyntheticFrame SyntheticFrameGenerator::frame(std::uint64_t index) const {
  const PresetParams& p = params_;
  std::mt19937_64 rng(mixSeed(seed_, index));
  SyntheticFrame f;
  f.cam = cam_;
  f.width = p.width;
  f.height = p.height;
  f.render_params.supersampling = p.supersampling;

  // Camera: looking down (x_C = x_I, y_C = −y_I, z_C = −z_I), then yaw and a small tilt;
  // or, for oblique views, pitched about its x axis by the view tilt and placed so that its
  // axis meets the floor at the drawn distance.
  const bool oblique = p.view_tilt_deg.max > 0.0;
  const double tilt = (oblique ? 0.0 : p.tilt_max_deg) * CV_PI / 180.0;
  const double roll = uniform(rng, -tilt, tilt), pitch = uniform(rng, -tilt, tilt);
  const double yaw = uniform(rng, -CV_PI, CV_PI);
  const double view_tilt = oblique ? uniform(rng, p.view_tilt_deg) * CV_PI / 180.0 : 0.0;
  const double view_distance = oblique ? uniform(rng, p.view_distance_m) : 0.0;
  const double altitude = oblique ? view_distance * std::cos(view_tilt) : uniform(rng, p.altitude_m);
  const vpRotationMatrix iRc = vpRotationMatrix(vpRxyzVector(0, 0, yaw)) *
                               vpRotationMatrix(vpRxyzVector(CV_PI, 0, 0)) *
                               vpRotationMatrix(vpRxyzVector(roll - view_tilt, pitch, 0));
  const double x0 = uniform(rng, -5.0, 5.0), y0 = uniform(rng, -5.0, 5.0);
  f.iTc = vpHomogeneousMatrix(vpTranslationVector(x0, y0, altitude), iRc);
  if (oblique) {
    // Move the camera back along its axis so that the axis meets the floor at (x0, y0).
    const vpColVector axis = iRc * vpColVector{0.0, 0.0, 1.0};
    f.iTc = vpHomogeneousMatrix(
        vpTranslationVector(x0 - view_distance * axis[0], y0 - view_distance * axis[1], altitude), iRc);
  }
  const vpHomogeneousMatrix cTi = f.iTc.inverse();

  // Floor: the view's footprint (with a border for blur and motion) at texel_m.
  double xmin = 1e9, ymin = 1e9, xmax = -1e9, ymax = -1e9;
  const double bw = 0.08 * p.width, bh = 0.08 * p.height;
  // An oblique view sees the floor up to the horizon: the floor (and the markers) stop
  // one view distance from where the axis meets it, and beyond lies the outside grey.
  const double reach = oblique ? view_distance : 1e9;
  for (double u : {-bw, 0.5 * p.width, p.width + bw})
    for (double v : {-bh, 0.5 * p.height, p.height + bh}) {
      double X, Y;
      if (!floorPointAt(f.iTc, cam_, u, v, X, Y)) {
        if (!oblique) continue;
        X = x0, Y = y0;  // towards the horizon: clipped to the reach below
      }
      X = std::clamp(X, x0 - reach, x0 + reach);
      Y = std::clamp(Y, y0 - reach, y0 + reach);
      xmin = std::min(xmin, X);
      xmax = std::max(xmax, X);
      ymin = std::min(ymin, Y);
      ymax = std::max(ymax, Y);
    }
  Floor& floor = f.scene.floor;
  floor.x_min = xmin - 0.05;
  floor.y_min = ymin - 0.05;
  floor.x_max = xmax + 0.05;
  floor.y_max = ymax + 0.05;
  // Texels per pixel where the axis meets the floor (the camera height for a downward view).
  floor.texel_m = (oblique ? view_distance : altitude) / f.cam.get_px() / p.texels_per_pixel;
  floor.base_grey = uniform(rng, 110.0, 170.0);
  floor.outside_grey = floor.base_grey;
  floor.seed = rng();

  // Markers: fully in view (unless allowed to be cut), papers apart, distinct ids.
  const int count = uniformInt(rng, p.markers_min, p.markers_max);
  std::vector<int> used_ids;
  for (int k = 0; k < count; ++k) {
    for (int attempt = 0; attempt < 60; ++attempt) {
      SceneMarker m;
      const bool may_cut = chance(rng, p.truncated_probability);
      if (!floorPointAt(f.iTc, cam_, uniform(rng, 0.0, p.width - 1.0),
                        uniform(rng, 0.0, p.height - 1.0), m.x, m.y))
        continue;
      m.yaw = uniform(rng, -CV_PI, CV_PI);
      m.side_m = p.marker_side_m;
      if (p.marker_angular_side_deg.max > 0.0) {
        const vpTranslationVector c = f.iTc.getTranslationVector();
        const double range = std::sqrt(std::pow(m.x - c[0], 2) + std::pow(m.y - c[1], 2) + c[2] * c[2]);
        m.side_m = 2.0 * range * std::tan(0.5 * uniform(rng, p.marker_angular_side_deg) * CV_PI / 180.0);
      }
      m.margin_modules = p.margin_modules;
      m.dictionary = p.dictionary;
      m.id = uniformInt(rng, 0, dictionary_size_ - 1);
      if (std::find(used_ids.begin(), used_ids.end(), m.id) != used_ids.end()) continue;
      auto cells = arucoMarkerCells(p.dictionary, m.id);
      if (!cells) continue;
      m.cells = *cells;
      const double half = m.paperHalfSideM();
      if (oblique && (m.x - half < floor.x_min || m.x + half > floor.x_max ||
                      m.y - half < floor.y_min || m.y + half > floor.y_max))
        continue;  // beyond the floor's reach
      bool ok = true;
      for (const SceneMarker& other : f.scene.markers)
        ok = ok && std::hypot(other.x - m.x, other.y - m.y) >
                       std::sqrt(2.0) * (half + other.paperHalfSideM()) + 0.01;
      if (!may_cut) {
        const double c = std::cos(m.yaw), s = std::sin(m.yaw);
        for (double a : {-half, half})
          for (double b : {-half, half})
            ok = ok && projectsInside(cTi, cam_, p.width, p.height, m.x + c * a - s * b,
                                      m.y + s * a + c * b, 2.0);
      }
      if (!ok) continue;
      m.paper_grey = uniform(rng, 215.0, 245.0);
      m.ink_grey = uniform(rng, 10.0, 35.0);
      if (chance(rng, p.stroke_probability))
        m.strokes = makeStrokes(rng, p, m.side_m, m.moduleM());
      used_ids.push_back(m.id);
      f.scene.markers.push_back(std::move(m));
      break;
    }
  }

  // Dark distractor blobs on the floor (under the papers, which cover them).
  const double area = (floor.x_max - floor.x_min) * (floor.y_max - floor.y_min);
  const int blobs = static_cast<int>(std::lround(p.blobs_per_m2 * area * uniform(rng, 0.5, 1.5)));
  for (int k = 0; k < blobs; ++k) {
    DistractorBlob b;
    b.x = uniform(rng, floor.x_min, floor.x_max);
    b.y = uniform(rng, floor.y_min, floor.y_max);
    b.radius_a = uniform(rng, p.blob_radius_m);
    b.radius_b = b.radius_a * uniform(rng, 0.3, 1.0);
    b.angle = uniform(rng, 0.0, CV_PI);
    b.grey = uniform(rng, 10.0, 70.0);
    f.scene.blobs.push_back(b);
  }

  if (chance(rng, p.shadow_probability)) {
    ShadowPatch s;
    s.x = uniform(rng, floor.x_min, floor.x_max);
    s.y = uniform(rng, floor.y_min, floor.y_max);
    s.radius_a = uniform(rng, 0.1, 0.5) * altitude;
    s.radius_b = s.radius_a * uniform(rng, 0.3, 1.0);
    s.angle = uniform(rng, 0.0, CV_PI);
    s.darkness = uniform(rng, 0.2, 0.6);
    s.softness_m = uniform(rng, 0.005, 0.05);
    f.scene.shadows.push_back(s);
  }
  auto square = [](double cx, double cy, double half, double angle) {
    std::vector<cv::Point2d> pts;
    for (int k = 0; k < 4; ++k) {
      const double a = angle + CV_PI / 4 + k * CV_PI / 2;  // counter-clockwise
      pts.emplace_back(cx + std::sqrt(2.0) * half * std::cos(a),
                       cy + std::sqrt(2.0) * half * std::sin(a));
    }
    return pts;
  };
  if (!f.scene.markers.empty() && chance(rng, p.occluder_probability)) {
    // A plate floating between camera and floor, over part of one marker.
    const SceneMarker& m = f.scene.markers[uniformInt(rng, 0, static_cast<int>(f.scene.markers.size()) - 1)];
    Obstacle o;
    const double half = uniform(rng, 0.3, 0.8) * m.side_m;
    const double off = uniform(rng, 0.6, 1.1) * (half + 0.5 * m.side_m);
    const double dir = uniform(rng, -CV_PI, CV_PI);
    o.footprint = square(m.x + off * std::cos(dir), m.y + off * std::sin(dir), half,
                         uniform(rng, 0.0, CV_PI));
    o.z_bottom = uniform(rng, 0.1, 0.3) * altitude;
    o.z_top = o.z_bottom + 0.01;
    o.grey = uniform(rng, 30.0, 200.0);
    f.scene.obstacles.push_back(o);
  }
  if (chance(rng, p.obstacle_probability)) {
    Obstacle o;
    double X = 0, Y = 0;
    floorPointAt(f.iTc, cam_, uniform(rng, 0.0, p.width - 1.0), uniform(rng, 0.0, p.height - 1.0), X, Y);
    o.footprint = square(X, Y, uniform(rng, 0.05, 0.2), uniform(rng, 0.0, CV_PI));
    o.z_top = uniform(rng, 0.1, 0.4) * altitude;
    o.grey = uniform(rng, 40.0, 200.0);
    f.scene.obstacles.push_back(o);
  }

  Optics& o = f.optics;
  o.blur_sigma_px = uniform(rng, p.blur_sigma_px);
  o.noise_sigma = uniform(rng, p.noise_sigma);
  o.seed = rng();
  const double g = uniform(rng, p.illumination_gradient);
  o.illumination_gradient = chance(rng, 0.5) ? g : -g;
  o.illumination_angle = uniform(rng, -CV_PI, CV_PI);
  o.vignetting = uniform(rng, p.vignetting);
  if (chance(rng, p.motion_probability)) {
    const double speed = uniform(rng, p.speed_mps), heading = uniform(rng, -CV_PI, CV_PI);
    o.velocity_i = cv::Vec3d(speed * std::cos(heading), speed * std::sin(heading), 0.0);
    o.angular_velocity_c = cv::Vec3d(0.0, 0.0, uniform(rng, -0.5, 0.5));
    o.exposure_s = p.exposure_s;
  }
  return f;
}

}  // namespace airground::render
