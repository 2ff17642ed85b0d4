# The bad-input probe (bad_input_probe.py): 52 mutated inputs of each format, 520 in all,
# each command under a 10 s timeout, fixed seed. One test per format so that ctest -j runs
# them side by side; each works in a temporary folder of its own. Formats the fixes of issue
# 16's other branches still have to pass are registered disabled unless
# AIRGROUND_PENDING_FIXES is ON.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(probe_formats world camera_xml camera_yaml dictionary pose_pairs extrinsics body_poses
    dataset_yaml ground_truth image)
# Every format passes since issue 16's fixes were merged; a format added before its reader
# is fixed goes here.
set(probe_pending "")
foreach(f IN LISTS probe_formats)
  add_test(NAME Probe.${f}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_probe.py
                   --airground $<TARGET_FILE:airground> --corpus ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus
                   --format ${f} --count 52 --seed 16 --timeout 10)
  set_tests_properties(Probe.${f} PROPERTIES LABELS probe TIMEOUT 1200)
  if(f STREQUAL world)
    # 52 missions of about 3 s: under the sanitizers they come near the 10 s timeout.
    set_tests_properties(Probe.${f} PROPERTIES LABELS "probe;long")
  endif()
  if(f IN_LIST probe_pending)
    set_property(TEST Probe.${f} APPEND PROPERTY LABELS pending)
    if(NOT AIRGROUND_PENDING_FIXES)
      set_tests_properties(Probe.${f} PROPERTIES DISABLED ON)
    endif()
  endif()
endforeach()
