#include "airground/control/evaluation/planner_scenes.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

namespace airground::control {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

BoxObstacle wallSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness) {
  BoxObstacle box;
  box.centre = 0.5 * (a + b);
  box.half_size = {0.5 * (b - a).norm(), 0.5 * thickness};
  box.yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
  return box;
}

// Clutter between start and goal, away from both.
void addClutter(PlannerScene& scene, int count, const PlannerSceneParams& p, Rng& rng) {
  const double length = scene.goal.x();
  for (int placed = 0, attempts = 0; placed < count && attempts < 50 * count; ++attempts) {
    const Eigen::Vector2d c(uniform(rng, 0.5, length - 0.5), uniform(rng, -1.6, 1.6));
    double size = 0.0;
    const bool circle = uniform(rng, 0.0, 1.0) < 0.5;
    CircleObstacle circ;
    BoxObstacle box;
    if (circle) {
      circ = {c, uniform(rng, p.min_circle_radius, p.max_circle_radius)};
      size = circ.radius;
    } else {
      box.centre = c;
      box.half_size = {0.5 * uniform(rng, p.min_box_side, p.max_box_side),
                       0.5 * uniform(rng, p.min_box_side, p.max_box_side)};
      box.yaw = uniform(rng, -M_PI, M_PI);
      size = box.half_size.norm();
    }
    if ((c - scene.start.position).norm() < p.keep_free_radius + size ||
        (c - scene.goal).norm() < p.keep_free_radius + size)
      continue;
    if (circle) scene.field.circles.push_back(circ);
    else scene.field.boxes.push_back(box);
    ++placed;
  }
}

PlannerScene drawScene(SceneKind kind, const PlannerSceneParams& p, Rng& rng) {
  PlannerScene scene;
  scene.kind = kind;
  const double length = uniform(rng, p.min_goal_distance, p.max_goal_distance);
  scene.goal = {length, uniform(rng, -0.5, 0.5)};
  scene.start.position = Eigen::Vector2d::Zero();
  scene.start.heading = uniform(rng, -M_PI / 2, M_PI / 2);
  const int clutter = std::uniform_int_distribution<int>(p.min_obstacles, p.max_obstacles)(rng);
  const double x_mid = uniform(rng, 0.4 * length, 0.6 * length);
  if (kind == SceneKind::kNarrowPassage) {
    // A wall across the way, from y = −3 to 3 m, with one gap.
    const double width = uniform(rng, p.min_passage_width, p.max_passage_width);
    const double y_gap = uniform(rng, -1.0, 1.0);
    scene.field.boxes.push_back(wallSegment({x_mid, -3.0}, {x_mid, y_gap - width / 2}, 0.1));
    scene.field.boxes.push_back(wallSegment({x_mid, y_gap + width / 2}, {x_mid, 3.0}, 0.1));
    addClutter(scene, clutter / 2, p, rng);
  } else if (kind == SceneKind::kDeadEnd) {
    // A U open toward the start, on the straight line to the goal.
    const double inner = uniform(rng, 0.8, 1.4), depth = uniform(rng, 0.6, 1.0);
    const double y_c = uniform(rng, -0.3, 0.3) + scene.goal.y() * x_mid / length;
    const double t = 0.08;
    scene.field.boxes.push_back(wallSegment({x_mid, y_c - inner / 2 - t}, {x_mid, y_c + inner / 2 + t}, 2 * t));
    scene.field.boxes.push_back(wallSegment({x_mid - depth, y_c - inner / 2 - t / 2}, {x_mid, y_c - inner / 2 - t / 2}, t));
    scene.field.boxes.push_back(wallSegment({x_mid - depth, y_c + inner / 2 + t / 2}, {x_mid, y_c + inner / 2 + t / 2}, t));
    addClutter(scene, clutter / 2, p, rng);
  } else {
    addClutter(scene, clutter, p, rng);
  }
  return scene;
}

}  // namespace

const char* toString(SceneKind kind) {
  switch (kind) {
    case SceneKind::kClutter: return "clutter";
    case SceneKind::kNarrowPassage: return "narrow_passage";
    case SceneKind::kDeadEnd: return "dead_end";
  }
  return "unknown";
}

bool isSolvable(const PlannerScene& scene, double clearance) {
  const double cell = 0.05;
  const Eigen::Vector2d lo(std::min(scene.start.position.x(), scene.goal.x()) - 1.5, -3.6);
  const Eigen::Vector2d hi(std::max(scene.start.position.x(), scene.goal.x()) + 1.5, 3.6);
  const int nx = static_cast<int>((hi.x() - lo.x()) / cell) + 1, ny = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
  auto cellOf = [&](const Eigen::Vector2d& q) {
    return std::pair<int, int>{static_cast<int>(std::lround((q.x() - lo.x()) / cell)),
                               static_cast<int>(std::lround((q.y() - lo.y()) / cell))};
  };
  auto centre = [&](int i, int j) { return Eigen::Vector2d(lo.x() + i * cell, lo.y() + j * cell); };
  std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
  auto free = [&](int i, int j) { return scene.field.signedDistance(centre(i, j)) >= clearance; };
  const auto [si, sj] = cellOf(scene.start.position);
  const auto [gi, gj] = cellOf(scene.goal);
  if (!free(si, sj) || !free(gi, gj)) return false;
  std::deque<std::pair<int, int>> open{{si, sj}};
  seen[si * ny + sj] = 1;
  while (!open.empty()) {
    const auto [i, j] = open.front();
    open.pop_front();
    if (i == gi && j == gj) return true;
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di, b = j + dj;
      if (a < 0 || b < 0 || a >= nx || b >= ny || seen[a * ny + b]) continue;
      seen[a * ny + b] = 1;
      if (free(a, b)) open.emplace_back(a, b);
    }
  }
  return false;
}

std::vector<PlannerScene> generatePlannerScenes(int count, std::uint64_t seed, const PlannerSceneParams& p) {
  Rng rng(seed);
  std::vector<PlannerScene> scenes;
  scenes.reserve(std::max(count, 0));
  while (static_cast<int>(scenes.size()) < count) {
    const double u = uniform(rng, 0.0, 1.0);
    const SceneKind kind = u < p.narrow_passage_share                      ? SceneKind::kNarrowPassage
                           : u < p.narrow_passage_share + p.dead_end_share ? SceneKind::kDeadEnd
                                                                           : SceneKind::kClutter;
    PlannerScene scene = drawScene(kind, p, rng);
    if (isSolvable(scene, p.solvable_clearance)) scenes.push_back(std::move(scene));
  }
  return scenes;
}

}  // namespace airground::control
