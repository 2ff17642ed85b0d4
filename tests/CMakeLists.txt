# One test executable per library; each subfolder adds its own.
# Helpers every test may use (tests/support/*.h).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
# Runs a program and checks its error exit and stderr (cmake -P; see the script).
set(AIRGROUND_EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_error.cmake)
# The test TEST_NAME: `airground ARGS...` exits with EXPECT_RC and prints exactly one line on
# stderr that matches EXPECT (the project's rule for bad input).
function(airground_error_test test_name expect_rc expect)
  set(cmd "$<TARGET_FILE:airground>")
  foreach(arg IN LISTS ARGN)
    string(APPEND cmd ";${arg}")
  endforeach()
  add_test(NAME ${test_name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DEXPECT_RC=${expect_rc}"
                   "-DEXPECT=${expect}" -DONE_LINE=ON -P ${AIRGROUND_EXPECT_ERROR})
endfunction()
add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(render)
add_subdirectory(datasets)
add_subdirectory(mission)
add_subdirectory(dds)
add_subdirectory(distributed)
add_subdirectory(perception)
add_subdirectory(calib)
add_subdirectory(live)
add_subdirectory(app)
add_subdirectory(reliability)
add_subdirectory(fuzz)
add_subdirectory(probe)
add_subdirectory(headers)
if(AIRGROUND_BUILD_PYTHON)
  add_subdirectory(python)
  add_subdirectory(install)
endif()
