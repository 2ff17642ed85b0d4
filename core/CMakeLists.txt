# Primitives shared by every library: error reporting (header-only) and running another
# program without a shell (the reports' gnuplot).
add_library(airground_core STATIC src/run_program.cpp)
target_include_directories(airground_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_core PRIVATE airground_warnings)
