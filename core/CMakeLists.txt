# Primitives shared by every library: error reporting and the stop signal (header-only),
# reading the files a user names and writing results atomically, the strict YAML reader,
# running another program without a shell (the reports' gnuplot), child processes, and the
# version of the project and its dependencies (airground/core/version.h, configured here).
find_package(Threads REQUIRED)
set(AIRGROUND_CORE_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
configure_file(version.h.in ${AIRGROUND_CORE_GENERATED}/airground/core/version.h @ONLY)
add_library(airground_core src/input_file.cpp src/run_program.cpp src/child_process.cpp src/yaml_reader.cpp)
airground_library(airground_core core
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include ${AIRGROUND_CORE_GENERATED})
target_link_libraries(airground_core PUBLIC Threads::Threads yaml-cpp PRIVATE airground_warnings)
