add_executable(test_calib
  pattern_detector_test.cpp
  intrinsic_calibration_test.cpp
  hand_eye_calibration_test.cpp
  calibration_files_test.cpp
)
target_link_libraries(test_calib PRIVATE airground_calib GTest::gtest_main airground_warnings)
gtest_discover_tests(test_calib DISCOVERY_MODE PRE_TEST)
