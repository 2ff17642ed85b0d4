# airground_datasets: the synthetic scene renderer, synthetic frame presets, the dataset
# format and loaders, detection evaluation.
add_library(airground_datasets
  src/scene.cpp
  src/floor_texture.cpp
  src/floor_pass.cpp
  src/scene_renderer.cpp
  src/lens_distortion.cpp
  src/marker_cells.cpp
  src/synthetic_frames.cpp
  src/truth_json.cpp
  src/dataset_format.cpp
  src/dataset_loader.cpp
  src/detection_evaluation.cpp
)
airground_library(airground_datasets datasets INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_datasets
  PUBLIC airground_perception airground_core airground_visp airground_opencv
         nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp airground_warnings)

# The demo frame of the README's main job: build/demo/frame.png and its camera.
add_executable(airground_demo_frame tools/demo_frame.cpp)
target_link_libraries(airground_demo_frame PRIVATE airground_datasets airground_warnings)
set(AIRGROUND_DEMO_DIR ${PROJECT_BINARY_DIR}/demo)
add_custom_command(
  OUTPUT ${AIRGROUND_DEMO_DIR}/frame.png ${AIRGROUND_DEMO_DIR}/camera.xml
  COMMAND ${CMAKE_COMMAND} -E make_directory ${AIRGROUND_DEMO_DIR}
  COMMAND airground_demo_frame ${AIRGROUND_DEMO_DIR}
  DEPENDS airground_demo_frame
  COMMENT "Rendering the demo frame build/demo/frame.png"
  VERBATIM)
add_custom_target(airground_demo ALL
  DEPENDS ${AIRGROUND_DEMO_DIR}/frame.png ${AIRGROUND_DEMO_DIR}/camera.xml)

# `airground dataset generate|eval` and `airground bench render`.
# Internal to the program (not installed): a static library.
add_library(airground_datasets_cli STATIC
  cli/dataset_commands.cpp
  cli/generate_command.cpp
  cli/eval_command.cpp
  cli/eval_report.cpp
  cli/progress_bar.cpp
  cli/render_benchmark.cpp
)
target_include_directories(airground_datasets_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(airground_datasets_cli
  PUBLIC airground_datasets CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp benchmark::benchmark airground_warnings)
