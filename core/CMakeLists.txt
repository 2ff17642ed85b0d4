# Primitives shared by every library: error reporting and the stop signal (header-only),
# reading the files a user names and writing results atomically, the strict YAML reader,
# running another program without a shell (the reports' gnuplot), and child processes.
find_package(Threads REQUIRED)
add_library(airground_core STATIC src/input_file.cpp src/run_program.cpp src/child_process.cpp src/yaml_reader.cpp)
target_include_directories(airground_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_core PUBLIC Threads::Threads yaml-cpp PRIVATE airground_warnings)
