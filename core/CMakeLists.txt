# Header-only primitives shared by every library (error reporting).
add_library(airground_core INTERFACE)
target_include_directories(airground_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
