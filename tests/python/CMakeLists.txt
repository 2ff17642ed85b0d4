# The Python module through Python's unittest, with the interpreter it was built for
# (Debian's /usr/bin/python3 by default); one ctest test per TestCase of test_airground.py.
foreach(case DetectTest BadArgumentsTest CameraFilesTest CalibrationTest PlannerTest ModuleTest)
  add_test(NAME Python.${case}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_airground.${case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${case} PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${AIRGROUND_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;AIRGROUND=$<TARGET_FILE:airground>;AIRGROUND_DEMO_DIR=${PROJECT_BINARY_DIR}/demo")
endforeach()
set_tests_properties(Python.CalibrationTest PROPERTIES TIMEOUT 300)
