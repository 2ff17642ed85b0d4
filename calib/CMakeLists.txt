# airground_calib: see DESIGN.md. Placeholder until its issue lands.
add_library(airground_calib INTERFACE)
target_include_directories(airground_calib INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
