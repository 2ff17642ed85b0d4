# One source per line, so branches adding tests merge cleanly.
add_executable(test_perception
  synthetic_marker_scene.cpp
  detection_matching.cpp
  apriltag_detector_test.cpp
  camera_file_test.cpp
  candidate_detector_test.cpp
  contour_candidates_test.cpp
  corner_refiner_test.cpp
  bench_detect_command_test.cpp
  detect_command_test.cpp
  floor_view_test.cpp
  frames_test.cpp
  marker_decoder_test.cpp
  marker_dictionary_test.cpp
  marker_fusion_test.cpp
  marker_localizer_test.cpp
  marker_pose_test.cpp
  opencv_aruco_detector_test.cpp
  pose_accuracy_test.cpp
  real_photos_test.cpp
  robust_marker_detector_test.cpp
  robust_detector_paper_frames_test.cpp
)
target_link_libraries(test_perception PRIVATE
  airground_perception airground_perception_cli airground_render airground_datasets airground_opencv GTest::gtest_main
  airground_warnings)
gtest_discover_tests(test_perception DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
