# How each library of the project is built, exported and installed (README, "Use it as a
# library"). Every library is `airground_<name>` in the build tree and `airground::<name>`
# to a user (an ALIAS here, the exported name after find_package(airground)).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AIRGROUND_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/airground)

# Installed programs and libraries find the project's libraries relative to themselves
# ($ORIGIN), whatever the prefix: /usr from the Debian package, a temporary prefix in a test.
# The build tree keeps CMake's build RPATH (build/airground runs as before).
function(airground_install_rpath target install_dir)
  file(RELATIVE_PATH rel "/prefix/${install_dir}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
  string(REGEX REPLACE "/$" "" rel "${rel}")
  if(rel STREQUAL "")
    set(rpath "$ORIGIN")
  else()
    set(rpath "$ORIGIN/${rel}")
  endif()
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "${rpath}")
endfunction()

# airground_library(TARGET EXPORT_NAME [INCLUDE_DIRS dir...]): versions, exports and installs
# a library of the project. INCLUDE_DIRS are its public header roots in the source tree
# (each holding airground/<part>/...); they are installed into include/.
function(airground_library target export_name)
  cmake_parse_arguments(ARG "" "" "INCLUDE_DIRS" ${ARGN})
  add_library(airground::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${export_name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${AIRGROUND_SOVERSION}
    POSITION_INDEPENDENT_CODE ON)
  airground_install_rpath(${target} ${CMAKE_INSTALL_LIBDIR})
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${dir}>)
    install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT devel
            FILES_MATCHING PATTERN "*.h")
  endforeach()
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT airgroundTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT devel
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  set_property(GLOBAL APPEND PROPERTY AIRGROUND_LIBRARIES ${target})
endfunction()
