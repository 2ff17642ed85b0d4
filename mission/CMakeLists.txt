# airground_mission: messages, bus, scheduler, nodes, allocator, the twin.
add_library(airground_mission
  src/messages.cpp
  src/in_process_bus.cpp
  src/scheduler.cpp
  src/task_allocator.cpp
  src/greedy_allocator.cpp
  src/hungarian_allocator.cpp
  src/visp_conversions.cpp
  src/world.cpp
  src/world_file.cpp
  src/world_generator.cpp
  src/coordinator_node.cpp
  src/gcs_node.cpp
  src/mission_summary.cpp
  src/error_budget.cpp
  src/mission_report.cpp
  src/sim_node.cpp
  src/uav_state_machine.cpp
  src/uav_node.cpp
  src/ugv_node.cpp
  src/mission_runner.cpp
  src/twin_camera.cpp
  src/twin_scene.cpp
  src/camera_marker_locator.cpp
)
target_include_directories(airground_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_mission
  PUBLIC airground_core airground_control airground_perception airground_datasets Eigen3::Eigen
  PRIVATE airground_calib yaml-cpp nlohmann_json::nlohmann_json airground_warnings)

# One process per node over Cyclone DDS (its own library: the twin does not need DDS).
add_subdirectory(distributed)

# The `airground mission`, `airground bench mission` and `airground bench allocation`
# subcommands; the default world is built in, so the program needs no file beside it.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/worlds/default.yaml AIRGROUND_DEFAULT_WORLD_YAML)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/worlds/paper_hardware.yaml AIRGROUND_PAPER_HARDWARE_WORLD_YAML)
configure_file(cli/default_world.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_world.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/worlds/default.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/worlds/paper_hardware.yaml)
add_library(airground_mission_cli
  cli/mission_commands.cpp
  cli/mission_command.cpp
  cli/allocation_bench.cpp
)
target_include_directories(airground_mission_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(airground_mission_cli
  PUBLIC airground_mission airground_distributed CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json benchmark::benchmark airground_warnings)

# The one program: every library's subcommands wired together.
add_executable(airground app/main.cpp)
target_compile_definitions(airground PRIVATE AIRGROUND_VERSION="${PROJECT_VERSION}")
target_link_libraries(airground PRIVATE
  airground_perception_cli
  airground_datasets_cli
  airground_mission_cli
  airground_control_cli
  airground_calib_cli
  airground_live_cli
  CLI11::CLI11 airground_warnings)
set_target_properties(airground PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
