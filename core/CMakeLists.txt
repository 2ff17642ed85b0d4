# Header-only primitives shared by every library (error reporting, the stop signal).
find_package(Threads REQUIRED)
add_library(airground_core INTERFACE)
target_include_directories(airground_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_core INTERFACE Threads::Threads)
