add_executable(test_calib
  calibration_target_renderer.cpp
  pattern_detector_test.cpp
  chessboard_scene_test.cpp
  intrinsic_calibration_test.cpp
  hand_eye_calibration_test.cpp
  calibration_files_test.cpp
  calib_commands_test.cpp
)
target_link_libraries(test_calib PRIVATE airground_calib airground_calib_cli airground_perception_cli GTest::gtest_main airground_warnings)
# The documented file examples are read by the tests, so that the docs stay runnable.
target_compile_definitions(test_calib PRIVATE AIRGROUND_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
gtest_discover_tests(test_calib DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
