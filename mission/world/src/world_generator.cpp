#include "airground/mission/world_generator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace airground::mission {
namespace {

// Distance between two obstacles' outlines, bounded below by sampling one outline.
double gapBetween(const Obstacle& a, const Obstacle& b) {
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& p : outline(a, 48)) gap = std::min(gap, signedDistance(b, p));
  for (const auto& p : outline(b, 48)) gap = std::min(gap, signedDistance(a, p));
  return gap;
}

}  // namespace

World randomWorld(std::uint64_t seed, const RandomWorldParams& p) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };

  World w;
  w.seed = seed;
  const double lx = uniform(p.min_side, p.max_side);
  const double ly = uniform(p.min_side, p.max_side);
  w.area.boundary = {{0.0, 0.0}, {lx, 0.0}, {lx, ly}, {0.0, ly}};
  w.area.is_rectangle = true;
  w.camera.body_T_camera = downwardCameraPose(0.05);

  // Start poses along the low-x edge: the UAV first, then the ground robots, spaced apart.
  const int ugvs = integer(p.min_ugvs, p.max_ugvs);
  std::vector<Eigen::Vector2d> starts;
  const double spacing = (ly - 0.6) / ugvs;
  const double y0 = uniform(0.3, 0.3 + std::max(0.0, spacing - 0.6));
  w.uav.start = Eigen::Vector3d(0.3, ly - 0.3, 0.0);
  starts.push_back(w.uav.start.head<2>());
  for (int i = 0; i < ugvs; ++i) {
    UgvSpec g;
    g.name = "ugv" + std::to_string(i);
    g.start = Eigen::Vector3d(uniform(0.25, 0.45), y0 + i * std::min(spacing, 0.45), uniform(-0.5, 0.5));
    starts.push_back(g.start.head<2>());
    w.ugvs.push_back(g);
  }

  // Markers: distinct ids, spaced apart, away from the border and the starts.
  const int markers = integer(p.min_markers, p.max_markers);
  std::vector<int> ids(50);
  std::iota(ids.begin(), ids.end(), 0);
  std::shuffle(ids.begin(), ids.end(), rng);
  for (int attempt = 0; attempt < 2000 && static_cast<int>(w.markers.size()) < markers; ++attempt) {
    MarkerSpec m;
    m.id = ids[w.markers.size()];
    m.position = {uniform(p.border, lx - p.border), uniform(p.border, ly - p.border)};
    m.yaw = uniform(-M_PI, M_PI);
    m.strokes = uniform(0.0, 1.0) < p.stroke_probability ? integer(1, 3) : 0;
    bool free = true;
    for (const auto& other : w.markers) free = free && (other.position - m.position).norm() >= p.marker_spacing;
    for (const auto& s : starts) free = free && (s - m.position).norm() >= 0.6;
    if (free) w.markers.push_back(m);
  }

  // Obstacles in the area, clear of markers and starts and of each other.
  const int obstacles = integer(p.min_obstacles, p.max_obstacles);
  for (int attempt = 0; attempt < 2000 && static_cast<int>(w.obstacles.size()) < obstacles; ++attempt) {
    Obstacle o;
    o.center = {uniform(0.9, lx - 0.3), uniform(0.3, ly - 0.3)};
    const int shape = integer(0, 2);
    if (shape == 0) {
      o.shape = Obstacle::Shape::kCircle;
      o.radius = uniform(0.08, 0.2);
    } else if (shape == 1) {
      o.shape = Obstacle::Shape::kBox;
      o.size = {uniform(0.1, 0.6), uniform(0.1, 0.6)};
      o.yaw = uniform(-M_PI, M_PI);
    } else {  // a triangle around the centre
      o.shape = Obstacle::Shape::kPolygon;
      const double a0 = uniform(0.0, 2.0 * M_PI);
      for (int k = 0; k < 3; ++k) {
        const double a = a0 + k * 2.0 * M_PI / 3.0 + uniform(-0.4, 0.4);
        const double r = uniform(0.1, 0.3);
        o.vertices.push_back(o.center + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
    }
    o.height = uniform(0.2, 0.5);
    bool free = true;
    for (const auto& m : w.markers) free = free && signedDistance(o, m.position) >= p.obstacle_clearance;
    for (const auto& s : starts) free = free && signedDistance(o, s) >= p.obstacle_clearance;
    for (const auto& other : w.obstacles) free = free && gapBetween(o, other) >= p.obstacle_gap;
    if (free) w.obstacles.push_back(o);
  }
  return w;
}

}  // namespace airground::mission
