add_executable(test_mission
  in_process_bus_test.cpp
  uav_state_machine_test.cpp
  scheduler_test.cpp
  task_allocator_test.cpp
  world_file_test.cpp
  world_generator_test.cpp
  coordinator_node_test.cpp
  gcs_report_test.cpp
  mission_runner_test.cpp
  twin_camera_test.cpp
  world_calibration_test.cpp
  error_budget_test.cpp
  report_browser_test.cpp
)
target_link_libraries(test_mission PRIVATE airground_mission airground_calib nlohmann_json::nlohmann_json
  GTest::gtest_main airground_warnings)
target_compile_definitions(test_mission PRIVATE AIRGROUND_WORLDS_DIR="${PROJECT_SOURCE_DIR}/mission/worlds")
gtest_discover_tests(test_mission DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
