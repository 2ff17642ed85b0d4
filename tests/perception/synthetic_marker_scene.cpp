#include "synthetic_marker_scene.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace airground::perception::test {

namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

cv::Matx33d rotation(const cv::Vec3d& axis_angle) {
  cv::Matx33d R;
  cv::Rodrigues(axis_angle, R);
  return R;
}

// Smooth random field in [0, 1] at the given size, from a coarse grid of cells.
cv::Mat smoothNoise(cv::Size size, int cells_x, std::mt19937_64& rng) {
  const int cells_y = std::max(2, cells_x * size.height / size.width);
  cv::Mat coarse(cells_y, cells_x, CV_32F);
  for (int r = 0; r < cells_y; ++r)
    for (int c = 0; c < cells_x; ++c) coarse.at<float>(r, c) = static_cast<float>(uniform(rng, 0, 1));
  cv::Mat fine;
  cv::resize(coarse, fine, size, 0, 0, cv::INTER_CUBIC);
  return fine;
}

// Maps marker-plane points (metres, M frame) to high-resolution image pixels.
cv::Point2f project(const cv::Matx33d& H, double x, double y) {
  const cv::Vec3d p = H * cv::Vec3d(x, y, 1.0);
  return {static_cast<float>(p[0] / p[2]), static_cast<float>(p[1] / p[2])};
}

}  // namespace

Scene renderScene(const cv::aruco::Dictionary& dictionary, const SceneOptions& o,
                  std::mt19937_64& rng) {
  const int s = o.supersampling;
  const cv::Size hi_size(o.width * s, o.height * s);
  // Output pixel x covers high-res pixels [s·x, s·x + s): its centre is s·x + (s-1)/2.
  const cv::Matx33d S(s, 0, 0.5 * (s - 1), 0, s, 0.5 * (s - 1), 0, 0, 1);
  const cv::Matx33d K(o.focal_px, 0, 0.5 * (o.width - 1), 0, o.focal_px, 0.5 * (o.height - 1),
                      0, 0, 1);

  // Floor: large smooth shading plus finer texture.
  cv::Mat floor = 110.0f + 90.0f * smoothNoise(hi_size, 6, rng) +
                  (smoothNoise(hi_size, 40, rng) - 0.5f) * 50.0f;

  const int bits = dictionary.markerSize + 2;
  const double module_m = o.marker_side_m / bits;
  const double total_m = (bits + 2.0 * o.margin_modules) * module_m;
  const int ppm = 24;  // texture pixels per module: finer than a high-res module
  const int tex_side = static_cast<int>(std::lround((bits + 2.0 * o.margin_modules) * ppm));
  // Texture pixel centre (u, v) -> marker plane (x right, y up), centred on the marker.
  const double px_m = total_m / tex_side;
  const cv::Matx33d T(px_m, 0, 0.5 * px_m - 0.5 * total_m, 0, -px_m, 0.5 * total_m - 0.5 * px_m,
                      0, 0, 1);

  Scene scene;
  std::vector<int> ids(static_cast<size_t>(dictionary.bytesList.rows));
  std::iota(ids.begin(), ids.end(), 0);
  std::shuffle(ids.begin(), ids.end(), rng);
  std::vector<cv::Point2d> centres;
  std::vector<double> radii;
  cv::Mat composite = floor.clone();

  for (int m = 0, attempts = 0; m < o.markers && attempts < 200; ++attempts) {
    const double z = uniform(rng, o.depth_min_m, o.depth_max_m);
    const double a = o.focal_px * o.marker_side_m / z;
    // Marker, margin and the reach of strokes, as a radius in output pixels.
    const double radius = 0.75 * a * (bits + 2.0 * o.margin_modules + 4.0) / bits;
    const cv::Point2d c(uniform(rng, radius, o.width - 1 - radius),
                        uniform(rng, radius, o.height - 1 - radius));
    bool free = radius * 2 < std::min(o.width, o.height);
    for (size_t k = 0; k < centres.size() && free; ++k)
      free = cv::norm(c - centres[k]) > radius + radii[k];
    if (!free) continue;

    // Pose: marker facing the camera (M's z towards it), yawed, tilted a few degrees.
    const double yaw = uniform(rng, 0, 2 * CV_PI);
    const double tilt = uniform(rng, 0, o.max_tilt_deg) * CV_PI / 180.0;
    const double tilt_dir = uniform(rng, 0, 2 * CV_PI);
    const cv::Matx33d facing(1, 0, 0, 0, -1, 0, 0, 0, -1);
    const cv::Matx33d R = rotation({tilt * std::cos(tilt_dir), tilt * std::sin(tilt_dir), 0}) *
                          facing * rotation({0, 0, yaw});
    const cv::Vec3d t((c.x - K(0, 2)) * z / o.focal_px, (c.y - K(1, 2)) * z / o.focal_px, z);
    const cv::Matx33d plane(R(0, 0), R(0, 1), t[0], R(1, 0), R(1, 1), t[1], R(2, 0), R(2, 1), t[2]);
    const cv::Matx33d H = K * plane;  // marker plane -> output pixels
    const cv::Matx33d H_hi = S * H;

    SceneMarker marker;
    marker.id = ids[static_cast<size_t>(m) % ids.size()];
    marker.side_px = a;
    marker.R = R;
    marker.t = t;
    const double h = 0.5 * o.marker_side_m;
    const double corner_xy[4][2] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
    for (int i = 0; i < 4; ++i) marker.corners[i] = project(H, corner_xy[i][0], corner_xy[i][1]);

    cv::Mat code;
    dictionary.drawMarker(marker.id, bits * ppm, code, 1);
    cv::Mat texture(tex_side, tex_side, CV_8U, cv::Scalar(255));
    const int margin_px = (tex_side - bits * ppm) / 2;
    code.copyTo(texture(cv::Rect(margin_px, margin_px, bits * ppm, bits * ppm)));
    cv::Mat texture_f, warped, alpha;
    texture.convertTo(texture_f, CV_32F);
    const cv::Matx33d W = H_hi * T;
    cv::warpPerspective(texture_f, warped, W, hi_size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::warpPerspective(cv::Mat(tex_side, tex_side, CV_32F, cv::Scalar(1)), alpha, W, hi_size,
                        cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    // White paper is not pure white under the floor's lighting.
    const double paper = uniform(rng, 0.85, 1.0);
    composite = composite.mul(1.0f - alpha) + warped.mul(alpha) * paper;

    if (uniform(rng, 0, 1) < o.stroke_probability) {
      marker.perturbed = true;
      const int strokes = std::uniform_int_distribution<int>(1, 3)(rng);
      for (int k = 0; k < strokes; ++k) {
        // Start just inside the black border on a random side, leave through the margin.
        const int side = std::uniform_int_distribution<int>(0, 3)(rng);
        const cv::Point2d out_dir[4] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
        const cv::Point2d along(-out_dir[side].y, out_dir[side].x);
        const cv::Point2d p0 = out_dir[side] * (h - 0.2 * module_m) +
                               along * (uniform(rng, -0.8, 0.8) * h);
        const double reach = (o.margin_modules + uniform(rng, 0.3, 2.0)) * module_m;
        const cv::Point2d p1 = p0 + out_dir[side] * (uniform(rng, 0.3, 1.0) * module_m) +
                               along * (uniform(rng, -1.5, 1.5) * module_m);
        const cv::Point2d p3 = p0 + out_dir[side] * reach + along * (uniform(rng, -2, 2) * module_m);
        const cv::Point2d p2 = p3 - out_dir[side] * (uniform(rng, 0.3, 1.0) * module_m) +
                               along * (uniform(rng, -1.5, 1.5) * module_m);
        std::vector<cv::Point> curve;
        for (int i = 0; i <= 40; ++i) {  // cubic Bézier
          const double u = i / 40.0, v = 1 - u;
          const cv::Point2d p = v * v * v * p0 + 3 * v * v * u * p1 + 3 * v * u * u * p2 + u * u * u * p3;
          const cv::Point2f q = project(H_hi, p.x, p.y);
          curve.emplace_back(cvRound(q.x), cvRound(q.y));
        }
        const double thickness = uniform(rng, 0.3, 0.8) * a / bits * s;
        cv::polylines(composite, curve, false, cv::Scalar(uniform(rng, 10, 50)),
                      std::max(1, static_cast<int>(std::lround(thickness))), cv::LINE_AA);
      }
    }
    scene.markers.push_back(marker);
    centres.push_back(c);
    radii.push_back(radius);
    ++m;
  }

  // Dark distractor blobs away from the markers.
  const double a_ref = o.focal_px * o.marker_side_m / (0.5 * (o.depth_min_m + o.depth_max_m));
  for (int k = 0, attempts = 0; k < o.distractor_blobs && attempts < 200; ++attempts) {
    const double r = uniform(rng, 0.1, 0.8) * a_ref;
    const cv::Point2d c(uniform(rng, 0, o.width - 1), uniform(rng, 0, o.height - 1));
    bool free = true;
    for (size_t i = 0; i < centres.size() && free; ++i) free = cv::norm(c - centres[i]) > r + radii[i];
    if (!free) continue;
    cv::ellipse(composite, cv::Point(cvRound(c.x * s), cvRound(c.y * s)),
                cv::Size(cvRound(r * s), cvRound(uniform(rng, 0.3, 1.0) * r * s)),
                uniform(rng, 0, 180), 0, 360, cv::Scalar(uniform(rng, 15, 70)), cv::FILLED,
                cv::LINE_AA);
    ++k;
  }

  cv::Mat image;
  cv::resize(composite, image, cv::Size(o.width, o.height), 0, 0, cv::INTER_AREA);
  const double sigma = uniform(rng, o.blur_sigma_min_px, o.blur_sigma_max_px);
  cv::GaussianBlur(image, image, cv::Size(0, 0), sigma);
  const double noise_sigma = uniform(rng, o.noise_sigma_min, o.noise_sigma_max);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(noise_sigma));
  for (int r = 0; r < image.rows; ++r) {
    float* row = image.ptr<float>(r);
    for (int c = 0; c < image.cols; ++c) row[c] += noise(rng);
  }
  image.convertTo(scene.image, CV_8U);  // rounds and saturates
  return scene;
}

}  // namespace airground::perception::test
