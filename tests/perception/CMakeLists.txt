# One source per line, so branches adding tests merge cleanly.
add_executable(test_perception
  synthetic_marker_scene.cpp
  candidate_detector_test.cpp
  marker_decoder_test.cpp
  corner_refiner_test.cpp
  robust_marker_detector_test.cpp
)
target_link_libraries(test_perception PRIVATE
  airground_perception GTest::gtest_main airground_warnings)
gtest_discover_tests(test_perception DISCOVERY_MODE PRE_TEST)
