add_executable(test_live
  body_pose_test.cpp
  frame_source_test.cpp
  live_pipeline_test.cpp
  live_run_test.cpp
  live_statistics_test.cpp
  stream_publisher_test.cpp
)
target_link_libraries(test_live PRIVATE airground_live airground_live_cli GTest::gtest_main airground_warnings)
gtest_discover_tests(test_live DISCOVERY_MODE PRE_TEST)
