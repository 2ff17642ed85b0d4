add_executable(test_datasets
  scene_renderer_test.cpp
  synthetic_frames_test.cpp
)
target_link_libraries(test_datasets PRIVATE airground_datasets GTest::gtest_main airground_warnings)
gtest_discover_tests(test_datasets DISCOVERY_MODE PRE_TEST)
