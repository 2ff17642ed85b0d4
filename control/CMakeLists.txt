# airground_control: see DESIGN.md. Placeholder until its issue lands.
add_library(airground_control INTERFACE)
target_include_directories(airground_control INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
