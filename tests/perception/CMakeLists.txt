# One source per line, so branches adding tests merge cleanly.
add_executable(test_perception
  synthetic_marker_scene.cpp
  detection_matching.cpp
  candidate_detector_test.cpp
  marker_decoder_test.cpp
  corner_refiner_test.cpp
  robust_marker_detector_test.cpp
  detector_accuracy_test.cpp
)
target_link_libraries(test_perception PRIVATE
  airground_perception airground_opencv GTest::gtest_main airground_warnings)
gtest_discover_tests(test_perception DISCOVERY_MODE PRE_TEST)
