add_executable(test_mission
  in_process_bus_test.cpp
  scheduler_test.cpp
  task_allocator_test.cpp
)
target_link_libraries(test_mission PRIVATE airground_mission GTest::gtest_main airground_warnings)
gtest_discover_tests(test_mission DISCOVERY_MODE PRE_TEST)
