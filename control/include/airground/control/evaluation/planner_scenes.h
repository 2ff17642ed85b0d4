#pragma once
// Random obstacle fields for evaluating local planners: circles and boxes between a start
// and a goal, some with a wall pierced by a narrow passage or with a dead end (a U open
// toward the start) on the way. Every scene is checked solvable (a grid search finds a
// path for the inflated robot), so a planner's failures are its own.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "airground/control/ground/obstacle_field.h"
#include "airground/control/ground/unicycle_model.h"

namespace airground::control {

enum class SceneKind { kClutter, kNarrowPassage, kDeadEnd };
const char* toString(SceneKind kind);

struct PlannerScene {
  SceneKind kind = SceneKind::kClutter;
  ObstacleField field;
  Pose2D start;                                   ///< the robot starts at rest here
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
};

struct PlannerSceneParams {
  double min_goal_distance = 4.0;     ///< start–goal distance range [m]
  double max_goal_distance = 6.0;
  int min_obstacles = 4;              ///< clutter obstacles per scene
  int max_obstacles = 10;
  double min_circle_radius = 0.08;    ///< [m]
  double max_circle_radius = 0.35;
  double min_box_side = 0.15;         ///< [m]
  double max_box_side = 0.7;
  double keep_free_radius = 0.45;     ///< nothing closer to the start or the goal [m]
  double narrow_passage_share = 0.2;  ///< share of scenes with a pierced wall
  double dead_end_share = 0.2;        ///< share of scenes with a U-shaped dead end
  double min_passage_width = 0.36;    ///< [m]; the TurtleBot3 Burger's disc is 0.21 m wide
  double max_passage_width = 0.55;
  double solvable_clearance = 0.14;   ///< the grid search keeps this far from obstacles [m]
};

/// count scenes from an explicit seed; the same (count, seed, params) gives the same scenes.
std::vector<PlannerScene> generatePlannerScenes(int count, std::uint64_t seed,
                                                const PlannerSceneParams& params = {});

/// True when a 4-connected grid path (cell 5 cm) keeps clearance from every obstacle.
bool isSolvable(const PlannerScene& scene, double clearance);

}  // namespace airground::control
