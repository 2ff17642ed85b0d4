cmake_minimum_required(VERSION 3.22)
# C: the DDS types idlc generates (mission/distributed) are C99.
project(airground VERSION 0.1.0 LANGUAGES C CXX)

# ViSP 3.5's headers do not compile as C++20 (template-id constructors), so C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AIRGROUND_BUILD_TESTS "Build the test suite" ON)
# The libraries are shared, with a SONAME (what a Debian user links against); the installed
# program and Python module find them through a relative RUNPATH (cmake/AirgroundInstall.cmake).
option(BUILD_SHARED_LIBS "Build the project's libraries as shared libraries" ON)
# The ABI of a 0.x release may change with every minor version: libairground_core.so.0.1.
set(AIRGROUND_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Issue 16's tools against bad input (README, Tests): a sanitizer build runs the suite with
# every report fatal; the fuzz build (clang only) adds the libFuzzer targets of tests/fuzz.
set(AIRGROUND_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(AIRGROUND_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies address,undefined)" OFF)
# Tests of bad inputs whose fixes are on other branches of issue 16: registered but disabled
# until the fixes are merged, so that every commit's suite passes.
option(AIRGROUND_PENDING_FIXES "Enable the bad-input tests that need issue 16's parser fixes" OFF)

# The Python module (python/): pybind11 and NumPy, for Debian's interpreter by default. Off
# in sanitizer and fuzz builds, whose instrumented module a plain interpreter cannot load.
if(AIRGROUND_SANITIZE OR AIRGROUND_FUZZ)
  set(airground_python_default OFF)
else()
  set(airground_python_default ON)
endif()
option(AIRGROUND_BUILD_PYTHON "Build the Python module airground (pybind11, NumPy)" ${airground_python_default})

if(AIRGROUND_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AIRGROUND_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # The libraries get coverage instrumentation; only the fuzz targets link libFuzzer's main.
  set(AIRGROUND_SANITIZE "address,undefined")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(AIRGROUND_SANITIZE)
  # Any report fails the run (no recovery), with stacks that keep their frames.
  add_compile_options(-fsanitize=${AIRGROUND_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${AIRGROUND_SANITIZE})
endif()

find_package(VISP 3.5 REQUIRED COMPONENTS visp_core visp_vision visp_detection visp_io visp_sensor visp_ar visp_robot)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio highgui aruco)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(pugixml 1.13 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(benchmark 1.6 REQUIRED)
find_package(Threads REQUIRED)
find_package(CycloneDDS 0.10 REQUIRED)  # the mission's processes over DDS (mission/distributed)
# Image headers are read before decoding (perception/image_file.h): stb_image, libtiff;
# PNGs and JPEGs are decoded with libpng and libjpeg to keep their messages off stderr.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(TIFF REQUIRED)
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)

include(cmake/AirgroundInstall.cmake)

# Warnings for our own targets only (third-party headers are system includes). Exported
# (a static build's libraries name it) but empty outside the build tree.
add_library(airground_warnings INTERFACE)
target_compile_options(airground_warnings INTERFACE
  $<BUILD_INTERFACE:-Wall> $<BUILD_INTERFACE:-Wextra> $<BUILD_INTERFACE:-Wpedantic>)

# ViSP's targets carry only library names; give its headers as system includes. Exported
# as airground::visp and airground::opencv with the libraries only: the installed config
# (cmake/airgroundConfig.cmake.in) finds ViSP and OpenCV again on the user's machine and
# adds their include folders, so no path of this machine is written into the export.
add_library(airground_visp INTERFACE)
foreach(dir IN LISTS VISP_INCLUDE_DIRS)
  target_include_directories(airground_visp SYSTEM INTERFACE $<BUILD_INTERFACE:${dir}>)
endforeach()
target_link_libraries(airground_visp INTERFACE ${VISP_LIBRARIES})

add_library(airground_opencv INTERFACE)
foreach(dir IN LISTS OpenCV_INCLUDE_DIRS)
  target_include_directories(airground_opencv SYSTEM INTERFACE $<BUILD_INTERFACE:${dir}>)
endforeach()
target_link_libraries(airground_opencv INTERFACE ${OpenCV_LIBS})

set_target_properties(airground_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(airground_visp PROPERTIES EXPORT_NAME visp)
set_target_properties(airground_opencv PROPERTIES EXPORT_NAME opencv)
install(TARGETS airground_warnings airground_visp airground_opencv EXPORT airgroundTargets)

add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(perception)
add_subdirectory(render)
add_subdirectory(datasets)
add_subdirectory(live)
add_subdirectory(calib)
add_subdirectory(mission)
if(AIRGROUND_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/AirgroundPackage.cmake)   # config, pkg-config, docs, msgs, CPack

if(AIRGROUND_BUILD_TESTS OR AIRGROUND_FUZZ)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
