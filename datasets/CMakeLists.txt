# airground_datasets: see DESIGN.md. Placeholder until its issue lands.
add_library(airground_datasets INTERFACE)
target_include_directories(airground_datasets INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
