add_executable(test_control
  saturation_test.cpp
  quaternion_log_test.cpp
  quadrotor_model_test.cpp
  quadrotor_controller_test.cpp
  coverage_flight_test.cpp
  trapezoidal_profile_test.cpp
  coverage_test.cpp
  unicycle_model_test.cpp
  scan_simulator_test.cpp
  dynamic_window_test.cpp
  local_planner_test.cpp
)
target_link_libraries(test_control PRIVATE airground_control GTest::gtest_main airground_warnings)
gtest_discover_tests(test_control DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
