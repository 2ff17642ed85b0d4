# airground_mission: messages, bus, nodes, allocator, the twin (lands with the mission issue).
add_library(airground_mission INTERFACE)
target_include_directories(airground_mission INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The one program: every library's subcommands wired together.
add_executable(airground app/main.cpp)
target_compile_definitions(airground PRIVATE AIRGROUND_VERSION="${PROJECT_VERSION}")
target_link_libraries(airground PRIVATE
  airground_perception_cli
  airground_control_cli
  airground_calib_cli
  CLI11::CLI11 airground_warnings)
set_target_properties(airground PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
