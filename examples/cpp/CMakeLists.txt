# A program of your own on the installed airground (README, "Use it as a library"):
#   cmake -S examples/cpp -B /tmp/detect-example -DCMAKE_PREFIX_PATH=<airground's prefix>
#   cmake --build /tmp/detect-example
#   /tmp/detect-example/detect_markers photo.jpg --dict 6X6_250
cmake_minimum_required(VERSION 3.22)
project(detect_markers_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Brings ViSP, OpenCV, Eigen, yaml-cpp and nlohmann_json with it.
find_package(airground 0.1 CONFIG REQUIRED)
message(STATUS "airground ${airground_VERSION} from ${airground_DIR}")

add_executable(detect_markers detect_markers.cpp)
target_link_libraries(detect_markers PRIVATE airground::perception)
