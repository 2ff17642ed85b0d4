add_executable(test_mission
  in_process_bus_test.cpp
  uav_state_machine_test.cpp
  scheduler_test.cpp
  task_allocator_test.cpp
  world_file_test.cpp
  world_generator_test.cpp
  coordinator_node_test.cpp
  sim_node_test.cpp
  gcs_report_test.cpp
  mission_runner_test.cpp
  twin_camera_test.cpp
  world_calibration_test.cpp
  error_budget_test.cpp
  report_browser_test.cpp
  mission_study_test.cpp
)
target_link_libraries(test_mission PRIVATE airground_mission airground_calib nlohmann_json::nlohmann_json
  GTest::gtest_main airground_warnings)
target_compile_definitions(test_mission PRIVATE AIRGROUND_WORLDS_DIR="${PROJECT_SOURCE_DIR}/mission/worlds")
gtest_discover_tests(test_mission DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

# Issue 14: a study in shards (one with --jobs 2), merged, is the one run's table.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Study.ShardsMergedGiveTheTableOfOneRun
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_shards_test.py $<TARGET_FILE:airground>
                 ${CMAKE_CURRENT_BINARY_DIR}/study_shards)
set_tests_properties(Study.ShardsMergedGiveTheTableOfOneRun PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "^ok")
