# The installed tree as a user sees it (install_test.py): the C++ and Python examples built
# and run against a `cmake --install` into build/tests/install/examples/prefix, and the
# Debian package's file list and dependencies.
set(photo /usr/share/doc/opencv-doc/opencv4/html/singlemarkersoriginal.jpg)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/install_test.py)
if(EXISTS ${photo})
  add_test(NAME Install.ExamplesRunAgainstTheInstalledTree
           COMMAND ${Python3_EXECUTABLE} ${script} examples --build ${PROJECT_BINARY_DIR}
                   --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/examples
                   --airground $<TARGET_FILE:airground> --python ${Python3_EXECUTABLE}
                   --photo ${photo} --demo-dir ${PROJECT_BINARY_DIR}/demo)
  set_tests_properties(Install.ExamplesRunAgainstTheInstalledTree PROPERTIES LABELS install TIMEOUT 300)
endif()
find_program(DPKG_DEB dpkg-deb)
find_program(DPKG_SHLIBDEPS dpkg-shlibdeps)
if(DPKG_DEB AND DPKG_SHLIBDEPS)
  add_test(NAME Install.DebianPackageFilesAndDepends
           COMMAND ${Python3_EXECUTABLE} ${script} deb --build ${PROJECT_BINARY_DIR}
                   --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/deb
                   --soversion ${AIRGROUND_SOVERSION})
  set_tests_properties(Install.DebianPackageFilesAndDepends PROPERTIES LABELS install TIMEOUT 600)
endif()
