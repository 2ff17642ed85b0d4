# The Python module airground (README, "Use it as a library"): the package airground/ (its
# __init__.py, type stubs) around the extension _airground, bindings over the project's own
# libraries. Built for Debian's interpreter (/usr/bin/python3, which has python3-numpy)
# unless -DPython3_EXECUTABLE names another; staged in build/python/ so that tests run it
# with PYTHONPATH=build/python, installed into AIRGROUND_PYTHON_INSTALL_DIR under the prefix.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 REQUIRED CONFIG)
set(AIRGROUND_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where the Python package airground is installed, relative to the prefix (Debian's dist-packages)")
set(AIRGROUND_PYTHON_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set(package_dir ${PROJECT_BINARY_DIR}/python/airground)

pybind11_add_module(airground_python MODULE src/airground_module.cpp)
target_link_libraries(airground_python PRIVATE
  airground_perception airground_calib airground_control airground_core airground_warnings)
set_target_properties(airground_python PROPERTIES
  OUTPUT_NAME _airground
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
airground_install_rpath(airground_python ${AIRGROUND_PYTHON_INSTALL_DIR}/airground)

set(python_files airground/__init__.py airground/__init__.pyi airground/py.typed)
foreach(file IN LISTS python_files)
  configure_file(${file} ${PROJECT_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

install(TARGETS airground_python LIBRARY DESTINATION ${AIRGROUND_PYTHON_INSTALL_DIR}/airground COMPONENT python)
install(FILES ${python_files} DESTINATION ${AIRGROUND_PYTHON_INSTALL_DIR}/airground COMPONENT python)
