# airground_live: the live camera pipeline (frame sources, capture/processing threads,
# body poses, JSON output, publishing, recording). Sits above perception and datasets.
add_library(airground_live
  src/body_pose_buffer.cpp
  src/body_pose_file.cpp
  src/body_pose_interpolation.cpp
  src/body_pose_source.cpp
  src/detection_display.cpp
  src/endpoint.cpp
  src/frame_queue.cpp
  src/frame_recorder.cpp
  src/frame_source.cpp
  src/frame_stamp.cpp
  src/image_sequence_source.cpp
  src/latency_histogram.cpp
  src/live_pipeline.cpp
  src/live_statistics.cpp
  src/marker_frame_processor.cpp
  src/stream_publisher.cpp
  src/udp_body_pose_receiver.cpp
  src/v4l2_frame_source.cpp
  src/video_file_source.cpp
)
airground_library(airground_live live INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airground_live
  PUBLIC airground_perception airground_datasets airground_core airground_visp airground_opencv Eigen3::Eigen
         nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp airground_warnings)

# The `airground live` subcommand.
# Internal to the program (not installed): a static library.
add_library(airground_live_cli STATIC
  cli/live_commands.cpp
  cli/live_run.cpp
)
target_include_directories(airground_live_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(airground_live_cli
  PUBLIC airground_live CLI11::CLI11
  PRIVATE airground_calib airground_warnings)

# Acceptance tools (docs/live.md): compare live's JSON lines with the test video's truth.
add_executable(airground_live_match tools/live_match.cpp)
target_link_libraries(airground_live_match PRIVATE airground_live CLI11::CLI11 airground_warnings)
set_target_properties(airground_live_match PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The acceptance video: the renderer over a field of markers, the camera flying.
add_executable(airground_live_test_video tools/live_test_video.cpp)
target_link_libraries(airground_live_test_video PRIVATE
  airground_live airground_render airground_calib CLI11::CLI11 airground_warnings)
set_target_properties(airground_live_test_video PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
