# Fuzz targets, one per input the project parses (README, Tests; issue 16). Each target's
# LLVMFuzzerTestOneInput is built twice:
#  - fuzz_replay_<target>, always: replays the committed seed corpus (corpus/<target>/) and
#    regression inputs (regressions/<target>/) in the ordinary test run;
#  - fuzz_<target>, with -DAIRGROUND_FUZZ=ON (clang): the libFuzzer program scripts/fuzz.sh runs.
# Regression inputs listed in regressions/PENDING still break today's parsers; their fixes are
# on other branches of issue 16, so their tests are registered disabled unless
# AIRGROUND_PENDING_FIXES is ON.
set(AIRGROUND_FUZZ_TARGETS
  world dataset_yaml ground_truth camera_xml camera_yaml dictionary pose_pairs extrinsics
  body_pose_file udp_pose_packet detector_image_file detector_raw_image robust_raw_image)
set(AIRGROUND_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_library(airground_fuzz_support STATIC fuzz_input.cpp dataset_folder.cpp marker_detectors.cpp)
target_link_libraries(airground_fuzz_support
  PUBLIC airground_mission airground_live airground_calib airground_datasets airground_perception airground_core
  PRIVATE airground_warnings)

file(STRINGS ${AIRGROUND_FUZZ_DIR}/regressions/PENDING pending REGEX "^[^#]")
if(AIRGROUND_FUZZ)
  add_custom_target(airground_fuzzers)
endif()
foreach(t IN LISTS AIRGROUND_FUZZ_TARGETS)
  add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${t} PRIVATE airground_fuzz_support airground_warnings)
  add_test(NAME Fuzz.${t}.corpus COMMAND fuzz_replay_${t} ${AIRGROUND_FUZZ_DIR}/corpus/${t})
  set_tests_properties(Fuzz.${t}.corpus PROPERTIES LABELS fuzz)
  file(GLOB regressions RELATIVE ${AIRGROUND_FUZZ_DIR}/regressions ${AIRGROUND_FUZZ_DIR}/regressions/${t}/*)
  set(fixed "")
  foreach(r IN LISTS regressions)
    if(r IN_LIST pending)
      get_filename_component(name ${r} NAME)
      add_test(NAME Fuzz.${t}.pending.${name} COMMAND fuzz_replay_${t} ${AIRGROUND_FUZZ_DIR}/regressions/${r})
      set_tests_properties(Fuzz.${t}.pending.${name} PROPERTIES LABELS "fuzz;pending" TIMEOUT 60)
      if(NOT AIRGROUND_PENDING_FIXES)
        set_tests_properties(Fuzz.${t}.pending.${name} PROPERTIES DISABLED ON)
      endif()
    else()
      list(APPEND fixed ${AIRGROUND_FUZZ_DIR}/regressions/${r})
    endif()
  endforeach()
  if(fixed)
    add_test(NAME Fuzz.${t}.regressions COMMAND fuzz_replay_${t} ${fixed})
    set_tests_properties(Fuzz.${t}.regressions PROPERTIES LABELS fuzz)
  endif()
  if(AIRGROUND_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE airground_fuzz_support airground_warnings)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(airground_fuzzers fuzz_${t})
  endif()
endforeach()
