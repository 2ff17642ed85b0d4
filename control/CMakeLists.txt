# airground_control: quadrotor, trajectories, ground robots, local planners (Eigen only).
add_library(airground_control
  src/quadrotor/saturation.cpp
  src/quadrotor/quaternion_log.cpp
  src/quadrotor/quadrotor_model.cpp
  src/quadrotor/quadrotor_controller.cpp
  src/trajectory/trapezoidal_profile.cpp
  src/trajectory/waypoint_trajectory.cpp
  src/trajectory/coverage_waypoints.cpp
  src/trajectory/polygon_coverage.cpp
  src/geometry/polygon2d.cpp
  src/ground/unicycle_model.cpp
  src/ground/lidar_scan.cpp
  src/ground/obstacle_field.cpp
  src/ground/scan_simulator.cpp
  src/planners/dynamic_window.cpp
  src/planners/local_planner.cpp
  src/planners/dwa_planner.cpp
  src/planners/gd_dwa_planner.cpp
  src/evaluation/planner_scenes.cpp
  src/evaluation/planner_episode.cpp
  src/evaluation/coverage_flight.cpp
)
airground_library(airground_control control INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_control
  PUBLIC airground_core Eigen3::Eigen
  PRIVATE airground_warnings)

# The `airground bench planners` and `airground bench flight` subcommands.
# Internal to the program (not installed): a static library.
add_library(airground_control_cli STATIC
  cli/control_commands.cpp
)
target_include_directories(airground_control_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(airground_control_cli
  PUBLIC airground_control CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json airground_warnings)
