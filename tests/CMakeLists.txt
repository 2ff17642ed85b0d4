# One test executable per library; each subfolder adds its own.
add_subdirectory(core)
add_subdirectory(control)
