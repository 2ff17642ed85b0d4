# airground_calib: intrinsic calibration, camera-to-body (hand-eye) calibration,
# calibration-file I/O and the synthetic calibration data they are validated on (rendered
# through airground_render).
add_library(airground_calib
  src/calibration_pattern.cpp
  src/pattern_detector.cpp
  src/pinhole_camera.cpp
  src/chessboard_scene.cpp
  src/intrinsic_calibration.cpp
  src/synthetic_calibration.cpp
  src/hand_eye_calibration.cpp
  src/yaml_pose.cpp
  src/extrinsics_file.cpp
  src/pose_pairs_file.cpp
)
airground_library(airground_calib calib INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_calib
  PUBLIC airground_render airground_perception airground_core airground_visp airground_opencv
  PRIVATE yaml-cpp airground_warnings)

# The `airground calib` subcommands.
# Internal to the program (not installed): a static library.
add_library(airground_calib_cli STATIC
  cli/calib_commands.cpp
  cli/intrinsics_command.cpp
  cli/extrinsics_command.cpp
  cli/synth_command.cpp
)
target_include_directories(airground_calib_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(airground_calib_cli
  PUBLIC airground_calib CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json airground_warnings)
