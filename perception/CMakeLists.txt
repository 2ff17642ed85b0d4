add_library(airground_perception
  src/apriltag_detector.cpp
  src/camera_file.cpp
  src/camera_model.cpp
  src/floor_view.cpp
  src/frames.cpp
  src/image_file.cpp
  src/marker_detector.cpp
  src/candidate_detector.cpp
  src/candidate_scales.cpp
  src/component_mask.cpp
  src/contour_candidates.cpp
  src/corner_refiner.cpp
  src/marker_decoder.cpp
  src/marker_detector_factory.cpp
  src/marker_dictionary.cpp
  src/marker_fusion.cpp
  src/marker_localizer.cpp
  src/marker_pose.cpp
  src/opencv_aruco_detector.cpp
  src/quad_fit.cpp
  src/robust_marker_detector.cpp
  src/threshold_components.cpp
)
airground_library(airground_perception perception INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_perception
  PUBLIC airground_core airground_visp airground_opencv Eigen3::Eigen
  PRIVATE pugixml::pugixml airground_warnings PkgConfig::STB TIFF::TIFF JPEG::JPEG PNG::PNG)

# The `airground detect` and `airground bench detect` subcommands.
# Internal to the program (not installed): a static library.
add_library(airground_perception_cli STATIC
  cli/bench_detect_command.cpp
  cli/detect_command.cpp
  cli/detect_debug.cpp
  cli/perception_commands.cpp
)
target_include_directories(airground_perception_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(airground_perception_cli
  PUBLIC airground_perception CLI11::CLI11
  PRIVATE airground_render nlohmann_json::nlohmann_json benchmark::benchmark airground_warnings)
