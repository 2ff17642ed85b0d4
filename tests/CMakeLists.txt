# One test executable per library; each subfolder adds its own.
# Helpers every test may use (tests/support/*.h).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
# Runs a program and checks its error exit and stderr (cmake -P; see the script).
set(AIRGROUND_EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_error.cmake)
add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(datasets)
add_subdirectory(mission)
add_subdirectory(perception)
add_subdirectory(calib)
add_subdirectory(live)
add_subdirectory(app)
add_subdirectory(reliability)
