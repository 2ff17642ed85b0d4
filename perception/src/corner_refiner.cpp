#include "airground/perception/corner_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "airground/perception/quad_fit.h"
#include "image_sampling.h"

namespace airground::perception {

namespace {

constexpr double kHuberC = 1.345;  // Huber's constant (95% efficiency), in pixels
// Points inside a side's robust line by more than half the band, rejected by it, or kept by
// it and outside it by more than half the band, that make fitEdgeLine search for the edge
// under the strokes: two, which the points' noise (σ ≈ 0.1 px) seldom gives, where a
// compromise between a clean run and a stroke's leaves the clean one inside and the
// stroke's outside, and a line on the stroke's run rejects the clean one.
constexpr size_t kInsideToSearch = 2;
constexpr double kInsideToSearchBy = 0.5;
// A robust line whose points scatter about it by more than this many times their own noise,
// and more than this fraction of the band (0.08 px at the default band: the noise estimate
// of a dozen points is itself noisy), is bent by a smooth stroke along its run: search too.
constexpr double kBentScatterNoise = 3.0;
constexpr double kBentScatterBand = 0.2;
// The search's band is 3σ of the points' noise, but at least this fraction of edge_band_px
// (0.15 px at its default): below it, blur and pixel sampling leave a straight edge's points
// off a line.
constexpr double kMinScoreBandFraction = 0.375;
constexpr double kRefitBandOfScoreBand = 1.5;

double median(std::vector<double> values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// Weighted total least squares: the line through the weighted centroid along the major
// axis of the weighted scatter matrix.
std::optional<Line2> fitLineWeighted(const std::vector<cv::Point2d>& points,
                                     const std::vector<double>& weights) {
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    sw += weights[i];
    sx += weights[i] * points[i].x;
    sy += weights[i] * points[i].y;
  }
  if (sw <= 0.0) return std::nullopt;
  const cv::Point2d c(sx / sw, sy / sw);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    const cv::Point2d d = points[i] - c;
    sxx += weights[i] * d.x * d.x;
    sxy += weights[i] * d.x * d.y;
    syy += weights[i] * d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // major axis
  return Line2{c, {std::cos(angle), std::sin(angle)}};
}

}  // namespace

std::vector<cv::Point2d> sideEdgePoints(const cv::Mat& grey, const cv::Point2d& from,
                                        const cv::Point2d& to, const cv::Point2d& outward_normal,
                                        double search_half_width_px,
                                        const CornerRefinerParams& params,
                                        std::vector<double>* along, std::vector<double>* sampled) {
  std::vector<cv::Point2d> points;
  if (along) along->clear();
  if (sampled) sampled->clear();
  const double length = cv::norm(to - from);
  if (length <= 0.0) return points;
  const double h = params.profile_step_px;
  const int half = std::max(2, static_cast<int>(std::ceil(search_half_width_px / h)));
  // Samples at offsets k·h for k in [-half-1, half+1].
  std::vector<double> profile(2 * half + 3);
  std::vector<double> gradient(2 * half + 2);
  // The centroid spans at most this many differences each side of the maximum: the width
  // of a blurred step, not the neighbouring edges.
  const int reach = std::max(1, static_cast<int>(std::lround(params.centroid_half_width_px / h)));

  const double t0 = params.end_margin_fraction;
  const int n = std::clamp(static_cast<int>(length * (1.0 - 2.0 * t0) / params.point_spacing_px), 2,
                           std::max(2, params.max_points_per_side - 1));
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + (1.0 - 2.0 * t0) * i / n;
    const cv::Point2d base = from + t * (to - from);
    if (sampled) sampled->push_back(t);
    // The profile is a segment; the image is convex, so its samples inside the pixel
    // centres are one run [k_lo, k_hi]. Near the image border the run is cut short: the
    // edge is still measured if it lies inside what is left (a marker whose corner is a
    // pixel from the border has its margin there, a few pixels wide at most), and a maximum
    // on the cut end is rejected below as one on the window's end is.
    const cv::Point2d first = base + ((-half - 1) * h) * outward_normal;
    const cv::Point2d step = h * outward_normal;
    const int base_k = half + 1;  // the sample at offset 0
    if (!insidePixelCentres(grey, base)) continue;
    const int k_last = static_cast<int>(profile.size()) - 1;
    int k_lo = base_k, k_hi = base_k;
    if (insidePixelCentres(grey, first) && insidePixelCentres(grey, first + static_cast<double>(k_last) * step)) {
      k_lo = 0, k_hi = k_last;  // both ends inside: the whole segment is (most profiles)
    } else {
      while (k_lo > 0 && insidePixelCentres(grey, first + static_cast<double>(k_lo - 1) * step)) --k_lo;
      while (k_hi < k_last && insidePixelCentres(grey, first + static_cast<double>(k_hi + 1) * step)) ++k_hi;
    }
    if (k_hi - k_lo < 3) continue;  // fewer than three differences: no maximum inside
    for (int k = k_lo; k <= k_hi; ++k) {
      const cv::Point2d p = first + static_cast<double>(k) * step;
      profile[k] = sampleBilinearInside(grey, p.x, p.y);
    }
    // Forward differences: gradient[k] is the slope between samples k and k+1, at offset
    // (k - half - 0.5)·h.
    const int g_lo = k_lo, g_hi = k_hi - 1;  // the differences inside the image
    int best = -1;
    for (int k = g_lo; k <= g_hi; ++k) {
      gradient[k] = (profile[k + 1] - profile[k]) / h;
      if (best < 0 || gradient[k] > gradient[best]) best = k;
    }
    // A maximum on the window's end (or where the image cuts it) means the edge lies beyond.
    if (gradient[best] < params.min_gradient || best == g_lo || best == g_hi) continue;
    // Edge = centroid of the gradient over the rising transition around the maximum. The
    // first moment of the derivative of a step blurred by any symmetric point-spread
    // function (pixel area included) is the step itself, where the parabola through the
    // peak is pulled towards pixel centres.
    int lo = best, hi = best;
    while (lo > g_lo && best - lo < reach && gradient[lo - 1] > 0.0) --lo;
    while (hi < g_hi && hi - best < reach && gradient[hi + 1] > 0.0) ++hi;
    double weight = 0.0, moment = 0.0;
    for (int k = lo; k <= hi; ++k) {
      weight += gradient[k];
      moment += gradient[k] * (k - half - 0.5);
    }
    points.push_back(base + (moment / weight * h) * outward_normal);
    if (along) along->push_back(t);
  }
  return points;
}

namespace {

/// Tukey-biweight IRLS from `line` on the points with use[i] (the others weigh 0), the
/// scale the MAD of those points' residuals. With `final_weights`, each point's weight for
/// the line returned.
std::optional<Line2> tukeyIterations(const std::vector<cv::Point2d>& points, const std::vector<bool>& use,
                                     Line2 line, const CornerRefinerParams& params,
                                     std::vector<double>* final_weights) {
  const size_t min_points = static_cast<size_t>(std::max(2, params.min_points_per_side));
  std::vector<double> residuals(points.size());
  std::vector<double> used_residuals;
  std::vector<double> weights(points.size(), 0.0);
  // The Tukey weights of `l`, and how many points keep one.
  auto weigh = [&](const Line2& l) {
    const cv::Point2d normal(-l.direction.y, l.direction.x);
    used_residuals.clear();
    for (size_t i = 0; i < points.size(); ++i) {
      residuals[i] = std::abs((points[i] - l.point).dot(normal));
      if (use[i]) used_residuals.push_back(residuals[i]);
    }
    // Robust scale: MAD of the residuals (1.4826 makes it σ for Gaussian noise).
    const double sigma = std::max(params.min_residual_sigma_px, 1.4826 * median(used_residuals));
    const double c = params.tukey_c * sigma;
    size_t kept = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      const double u = residuals[i] / c;
      weights[i] = use[i] && u < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;  // Tukey biweight
      kept += weights[i] > 0.0 ? 1 : 0;
    }
    return kept;
  };
  for (int iteration = 0; iteration < params.robust_iterations; ++iteration) {
    if (weigh(line) < min_points) return std::nullopt;
    const std::optional<Line2> refit = fitLineWeighted(points, weights);
    if (!refit) return std::nullopt;
    line = *refit;
  }
  if (final_weights) {
    // The weights of the line returned (the loop above left those of the one before it).
    weigh(line);
    *final_weights = weights;
  }
  return line;
}

/// Distances of the points to `line`, positive on the side `outward` points to.
void signedResiduals(const std::vector<cv::Point2d>& points, const Line2& line, const cv::Point2d& outward,
                     std::vector<double>& residuals) {
  cv::Point2d normal(-line.direction.y, line.direction.x);
  if (normal.dot(outward) < 0.0) normal = -normal;
  residuals.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) residuals[i] = (points[i] - line.point).dot(normal);
}

}  // namespace

std::optional<Line2> fitLineRobust(const std::vector<cv::Point2d>& points,
                                   const CornerRefinerParams& params, std::vector<double>* final_weights) {
  const size_t min_points = static_cast<size_t>(std::max(2, params.min_points_per_side));
  if (points.size() < min_points) return std::nullopt;
  std::vector<double> weights(points.size(), 1.0);
  // Start: total least squares reweighted with Huber weights (c = 1.345 px, as
  // cv::fitLine's DIST_HUBER), from the unweighted fit: robust enough for the Tukey
  // iterations below, deterministic, and without cv::fitLine's 20 random restarts.
  std::optional<Line2> start = fitLineWeighted(points, weights);
  if (!start) return std::nullopt;
  Line2 line = *start;
  for (int iteration = 0; iteration < params.huber_iterations; ++iteration) {
    const cv::Point2d normal(-line.direction.y, line.direction.x);
    for (size_t i = 0; i < points.size(); ++i) {
      const double r = std::abs((points[i] - line.point).dot(normal));
      weights[i] = r <= kHuberC ? 1.0 : kHuberC / r;
    }
    start = fitLineWeighted(points, weights);
    if (!start) return std::nullopt;
    line = *start;
  }
  return tukeyIterations(points, std::vector<bool>(points.size(), true), line, params, final_weights);
}

std::optional<Line2> fitEdgeLine(const std::vector<cv::Point2d>& points, const cv::Point2d& outward_normal,
                                 const cv::Point2d& expected_direction, const CornerRefinerParams& params,
                                 std::vector<double>* final_weights) {
  const size_t min_points = static_cast<size_t>(std::max(2, params.min_points_per_side));
  if (points.size() < min_points) return std::nullopt;
  const double band = params.edge_band_px;
  std::vector<double> residuals;
  std::vector<double> robust_weights;
  const std::optional<Line2> robust = fitLineRobust(points, params, &robust_weights);
  auto keepRobust = [&]() {
    if (final_weights) *final_weights = std::move(robust_weights);  // called once, on return
    return robust;
  };
  // The points' own noise, from their second differences along the normal (a line's
  // vanish; σ√6 for white noise; a smooth stroke's are small too).
  double noise = band;
  if (points.size() >= 5) {
    std::vector<double> second;
    for (size_t i = 1; i + 1 < points.size(); ++i)
      second.push_back(std::abs((points[i - 1] - 2.0 * points[i] + points[i + 1]).dot(outward_normal)));
    noise = 1.4826 * median(second) / std::sqrt(6.0);
  }
  if (robust) {
    // One pass over the robust line's residuals: the points inside it and (of those it
    // keeps) outside it by more than half the band, those it rejects, and their scatter
    // about it (RMS, weighed as it weighs them): the points' noise on a straight edge, more
    // where the line bends across a smooth stroke's run.
    signedResiduals(points, *robust, outward_normal, residuals);
    const double by = kInsideToSearchBy * band;
    size_t inside = 0, rejected = 0, outside = 0;
    double sum = 0.0, weight = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const double r = residuals[i], w = robust_weights[i];
      inside += r < -by ? 1 : 0;
      rejected += w == 0.0 ? 1 : 0;
      outside += r > by && w > 0.0 ? 1 : 0;
      sum += w * r * r;
      weight += w;
    }
    const double scatter = weight > 0.0 ? std::sqrt(sum / weight) : 0.0;
    if (inside < kInsideToSearch && rejected < kInsideToSearch && outside < kInsideToSearch &&
        !(scatter > std::max(kBentScatterNoise * noise, kBentScatterBand * band))) {
      return keepRobust();
    }
  }
  // The edge's lower envelope: of the lines through two points at least a quarter of the
  // points' extent apart, the one with the most points on it (each weighing as Tukey's
  // biweight with the band for constant: a printed edge is straight to the points' noise,
  // the far side of a curved stroke is not), less two for each point inside it by more than
  // the band (inside the true edge there is noise only; outside, there may be a stroke),
  // less the penalty for its angle to the expected direction.
  double extent = 0.0;
  for (const cv::Point2d& p : points) extent = std::max(extent, cv::norm(p - points.front()));
  const double min_base = 0.25 * extent;
  // The band the score counts a point on a line within: down to 3σ of the points' own
  // noise, so that a line leaning across a smooth stroke's run does not collect as many
  // points as the edge's own straight run.
  const double score_band = std::clamp(3.0 * noise, kMinScoreBandFraction * band, band);
  std::optional<Line2> best;
  double best_score = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = i + 1; j < points.size(); ++j) {
      const cv::Point2d d = points[j] - points[i];
      const double length = cv::norm(d);
      if (length < min_base || !(length > 0.0)) continue;
      const Line2 l{points[i], d / length};
      signedResiduals(points, l, outward_normal, residuals);
      double score = 0.0;
      for (const double r : residuals) {
        const double u = r / score_band;
        score += r < -band ? -2.0 : std::abs(u) < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;
      }
      // Angle between the line and the expected direction, 0 to 90°.
      const double cosine = std::min(1.0, std::abs(l.direction.dot(expected_direction)));
      score -= params.edge_direction_penalty_per_deg * std::acos(cosine) * 180.0 / CV_PI;
      if (score > best_score) best_score = score, best = l;
    }
  }
  if (!best) return keepRobust();
  // Least squares on the points within 1.5 times the search's band (at most the band), then
  // Tukey on them alone: the strokes' points outside it take no part, whatever their number.
  // With edge_band_px, a smooth stroke's first points bend the line again (accuracy suite's
  // strokes set: corner RMS 0.190 px against 0.178); with the search's band itself, too few
  // points of a real edge remain (ViSP's AprilTag photo, tag 8: 0.57 px off the truth
  // against 0.31).
  const double refit_band = std::min(band, kRefitBandOfScoreBand * score_band);
  std::vector<bool> use(points.size());
  std::vector<double> weights(points.size());
  Line2 line = *best;
  for (int iteration = 0; iteration < 2; ++iteration) {
    signedResiduals(points, line, outward_normal, residuals);
    size_t used = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      use[i] = std::abs(residuals[i]) <= refit_band;
      weights[i] = use[i] ? 1.0 : 0.0;
      used += use[i] ? 1 : 0;
    }
    if (used < min_points) return keepRobust();
    const std::optional<Line2> refit = fitLineWeighted(points, weights);
    if (!refit) return keepRobust();
    line = *refit;
  }
  return tukeyIterations(points, use, line, params, final_weights);
}

std::optional<cv::Point2d> intersect(const Line2& l1, const Line2& l2) {
  const double det = l1.direction.x * l2.direction.y - l1.direction.y * l2.direction.x;
  if (std::abs(det) < 1e-6) return std::nullopt;
  const cv::Point2d d = l2.point - l1.point;
  const double s = (d.x * l2.direction.y - d.y * l2.direction.x) / det;
  return l1.point + s * l1.direction;
}

namespace {

/// Of the positions in `sampled` on the half of a side next to one end (near_start: t < 0.5),
/// the fraction whose point (at `along`) kept a weight.
float cleanFraction(const std::vector<double>& sampled, const std::vector<double>& along,
                    const std::vector<double>& weights, bool near_start) {
  auto near = [&](double t) { return near_start ? t < 0.5 : t >= 0.5; };
  const auto searched = std::count_if(sampled.begin(), sampled.end(), near);
  if (searched == 0) return 0.0f;
  std::ptrdiff_t kept = 0;
  for (size_t i = 0; i < along.size(); ++i) kept += near(along[i]) && weights[i] > 0.0 ? 1 : 0;
  return static_cast<float>(kept) / static_cast<float>(searched);
}

}  // namespace

std::optional<RefinedCorners> refineMarkerCorners(const cv::Mat& grey,
                                                  const std::array<cv::Point2f, 4>& corners,
                                                  const CornerRefinerParams& params) {
  // Per side, of the last pass: where the side was searched, where it gave edge points,
  // and their final weights (the per-corner confidence).
  std::array<std::vector<double>, 4> sampled, along, weights;
  std::array<cv::Point2d, 4> current;
  for (int i = 0; i < 4; ++i) current[i] = corners[i];
  const double mean_side = quadMeanSide(corners);
  const double max_shift = params.max_corner_shift_fraction * mean_side;

  for (int pass = 0; pass < params.passes; ++pass) {
    // Later passes start from refined lines, so a narrower window suffices.
    const double half_width =
        std::max(params.min_search_half_width_px,
                 params.search_half_width_fraction * mean_side / (1 << pass));
    std::array<Line2, 4> lines;
    for (int i = 0; i < 4; ++i) {
      const cv::Point2d from = current[i];
      const cv::Point2d to = current[(i + 1) % 4];
      const cv::Point2d dir = (to - from) / cv::norm(to - from);
      // Clockwise in the image (y down): the outward normal is the direction turned left.
      const cv::Point2d outward(dir.y, -dir.x);
      // Passes before the last only place the next one's search window: up to half the
      // points, keeping twice the minimum a side needs.
      CornerRefinerParams pass_params = params;
      if (pass + 1 < params.passes) {
        const double usable = cv::norm(to - from) * (1.0 - 2.0 * params.end_margin_fraction);
        pass_params.point_spacing_px = std::clamp(usable / (2.0 * params.min_points_per_side),
                                                  params.point_spacing_px, 2.0 * params.point_spacing_px);
        pass_params.max_points_per_side = std::max(2 * params.min_points_per_side,
                                                   params.max_points_per_side / 2);
      }
      const bool last = pass + 1 == params.passes;
      // The opposite side, run the other way: what this side's direction should be, near
      // enough, for a square seen in perspective.
      const cv::Point2d opposite = current[(i + 2) % 4] - current[(i + 3) % 4];
      const std::optional<Line2> line = fitEdgeLine(
          sideEdgePoints(grey, from, to, outward, half_width, pass_params, last ? &along[i] : nullptr,
                         last ? &sampled[i] : nullptr),
          outward, opposite / cv::norm(opposite), pass_params, last ? &weights[i] : nullptr);
      if (!line) return std::nullopt;
      lines[i] = *line;
    }
    for (int i = 0; i < 4; ++i) {
      // Corner i is where side i-1 (ending at it) meets side i (starting at it).
      const std::optional<cv::Point2d> corner = intersect(lines[(i + 3) % 4], lines[i]);
      if (!corner) return std::nullopt;
      current[i] = *corner;
    }
  }

  RefinedCorners refined;
  for (int i = 0; i < 4; ++i) {
    if (cv::norm(current[i] - cv::Point2d(corners[i])) > max_shift) return std::nullopt;
    refined.corners[i] = cv::Point2f(current[i]);
    // Corner i ends side i-1 (its far half) and starts side i (its near half).
    const int before = (i + 3) % 4;
    refined.confidence[i] = std::min(cleanFraction(sampled[before], along[before], weights[before], false),
                                     cleanFraction(sampled[i], along[i], weights[i], true));
  }
  return refined;
}

}  // namespace airground::perception
