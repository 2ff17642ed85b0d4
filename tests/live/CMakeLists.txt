add_executable(test_live
  body_pose_test.cpp
  frame_source_test.cpp
  frame_stamp_test.cpp
  live_pipeline_test.cpp
  live_run_test.cpp
  live_statistics_test.cpp
  marker_frame_processor_test.cpp
  stream_publisher_test.cpp
)
target_link_libraries(test_live PRIVATE airground_live airground_live_cli airground_calib GTest::gtest_main airground_warnings)
gtest_discover_tests(test_live DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

# airground_live_match (the acceptance tool) on malformed input: a one-line error naming the
# file and line and a non-zero exit, never an uncaught exception or a division by zero.
set(live_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(live_match_error_test name truth live expect)
  add_test(NAME LiveMatch.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:airground_live_match>;${live_data}/${truth};${live_data}/${live}"
                   "-DEXPECT=${expect}" -P ${AIRGROUND_EXPECT_ERROR})
endfunction()
live_match_error_test(LineWithoutFrameIsAnErrorNamingTheLine truth_one_frame.jsonl live_without_frame.jsonl
                      "live_without_frame.jsonl:1: [^\n]*'frame' not found")
live_match_error_test(CornersThatAreNotAnArrayAreAnErrorNamingTheLine truth_one_frame.jsonl
                      live_corners_not_array.jsonl "live_corners_not_array.jsonl:1: ")
live_match_error_test(EmptyTruthIsAnError truth_empty.jsonl live_without_frame.jsonl "truth_empty.jsonl: no frames")
