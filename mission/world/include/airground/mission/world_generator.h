#pragma once
// Random worlds for the mission's success-rate bench: the reference platform (one UAV,
// the default camera, motion capture and LiDAR) over a random area with random markers,
// obstacles and start poses. The same seed always gives the same world, and every world
// passes validateWorld(); obstacles keep a free corridor around every marker and start
// pose and between each other, so every target is reachable.

#include <cstdint>

#include "airground/mission/world.h"

namespace airground::mission {

struct RandomWorldParams {
  double min_side = 3.0, max_side = 5.0;  ///< area sides (rectangle), m
  int min_ugvs = 2, max_ugvs = 4;
  int min_markers = 3, max_markers = 8;
  int min_obstacles = 2, max_obstacles = 5;
  double border = 0.35;          ///< markers stay this far inside the area, m
  double marker_spacing = 0.4;   ///< least distance between two markers, m
  double obstacle_clearance = 0.45;  ///< least gap from an obstacle to a marker or a start, m
  double obstacle_gap = 0.55;    ///< least gap between two obstacles (a robot passes), m
  double stroke_probability = 0.4;   ///< chance a marker gets strokes in its margin
};

World randomWorld(std::uint64_t seed, const RandomWorldParams& params = {});

}  // namespace airground::mission
