# What `cmake --install` puts besides the libraries (cmake/AirgroundInstall.cmake) and the
# program: the CMake package (airgroundConfig.cmake, its version, the exported targets), a
# pkg-config file, the docs, the ROS 2 interface package and the IDL; and the Debian package
# CPack makes from it all (`cpack -G DEB` in the build folder).

get_property(AIRGROUND_LIBRARY_TARGETS GLOBAL PROPERTY AIRGROUND_LIBRARIES)
set(AIRGROUND_EXPORTED_NAMES)
set(AIRGROUND_PC_LIBS)
# Most dependent first, for the linker.
list(REVERSE AIRGROUND_LIBRARY_TARGETS)
foreach(target IN LISTS AIRGROUND_LIBRARY_TARGETS)
  get_target_property(name ${target} EXPORT_NAME)
  list(APPEND AIRGROUND_EXPORTED_NAMES airground::${name})
  string(APPEND AIRGROUND_PC_LIBS " -l${target}")
endforeach()
string(STRIP "${AIRGROUND_PC_LIBS}" AIRGROUND_PC_LIBS)
string(REPLACE ";" " " AIRGROUND_EXPORTED_NAMES "${AIRGROUND_EXPORTED_NAMES}")
set(AIRGROUND_VISP_MIN 3.5)
set(AIRGROUND_VISP_COMPONENTS "visp_core visp_vision visp_detection visp_io visp_sensor visp_ar visp_robot")
set(AIRGROUND_OPENCV_MIN 4.6)
set(AIRGROUND_OPENCV_COMPONENTS "core imgproc imgcodecs calib3d videoio highgui aruco")

install(EXPORT airgroundTargets NAMESPACE airground:: DESTINATION ${AIRGROUND_CMAKE_INSTALL_DIR}
        COMPONENT devel)
configure_package_config_file(cmake/airgroundConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/airgroundConfig.cmake
  INSTALL_DESTINATION ${AIRGROUND_CMAKE_INSTALL_DIR})
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/airgroundConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/airgroundConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/airgroundConfigVersion.cmake
        DESTINATION ${AIRGROUND_CMAKE_INSTALL_DIR} COMPONENT devel)

# pkg-config: relocatable (the prefix is found from the .pc file's own folder).
file(RELATIVE_PATH AIRGROUND_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" AIRGROUND_PC_TO_PREFIX "${AIRGROUND_PC_TO_PREFIX}")
configure_file(cmake/airground.pc.in ${PROJECT_BINARY_DIR}/cmake/airground.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/airground.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT devel)

# Docs, the ROS 2 interface package (share/airground_msgs, where colcon's install puts an
# interface package's msg/ and package.xml) and the IDL the DDS types are generated from.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT doc)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT doc)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT doc)
install(DIRECTORY msgs/airground_msgs/msg DESTINATION ${CMAKE_INSTALL_DATADIR}/airground_msgs
        COMPONENT runtime)
install(FILES msgs/airground_msgs/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/airground_msgs
        COMPONENT runtime)
install(DIRECTORY msgs/idl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/airground/idl COMPONENT runtime)

# The Debian package: one airground_<version>_<arch>.deb with the program, the libraries,
# the headers and CMake package, the Python module, docs and messages, installed into /usr.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME airground)
set(CPACK_PACKAGE_VENDOR "airground")
set(CPACK_PACKAGE_CONTACT "airground maintainers <airground@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Cooperative air-ground target search: robust fiducial markers, calibration, planners")
set(CPACK_PACKAGE_DESCRIPTION
    "The airground program, its C++ libraries (CMake package airground, pkg-config airground),\nthe Python module airground and the ROS 2 interface files of the mission's messages.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries' dependencies from dpkg-shlibdeps; the Python module needs
# Debian's interpreter and NumPy, the mission's figures gnuplot; building against the
# package needs the -dev packages its CMake config finds.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "gnuplot-nox | gnuplot, libvisp-dev, libopencv-dev, libopencv-contrib-dev, libeigen3-dev, libyaml-cpp-dev, nlohmann-json3-dev")
include(CPack)
