# One test executable per library; each subfolder adds its own.
add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(datasets)
add_subdirectory(mission)
add_subdirectory(perception)
add_subdirectory(calib)
add_subdirectory(live)
