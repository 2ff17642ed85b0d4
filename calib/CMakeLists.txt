# airground_calib: intrinsic calibration, camera-to-body (hand-eye) calibration,
# calibration-file I/O and the synthetic calibration data they are validated on.
add_library(airground_calib
  src/calibration_pattern.cpp
  src/pattern_detector.cpp
  src/pinhole_camera.cpp
  src/calibration_target_renderer.cpp
  src/intrinsic_calibration.cpp
  src/synthetic_calibration.cpp
  src/hand_eye_calibration.cpp
  src/yaml_pose.cpp
  src/extrinsics_file.cpp
  src/pose_pairs_file.cpp
)
target_include_directories(airground_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_calib
  PUBLIC airground_perception airground_core airground_visp airground_opencv
  PRIVATE yaml-cpp airground_warnings)
