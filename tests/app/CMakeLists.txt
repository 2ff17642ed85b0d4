# The airground program itself on bad arguments: one line that names the command and the
# argument, and a non-zero exit (2 for arguments the parser refuses), never CLI11's
# two-line message and its own exit codes.
function(app_error_test name expect_rc expect)
  airground_error_test(App.${name} ${expect_rc} "${expect}" ${ARGN})
endfunction()
set(out ${CMAKE_CURRENT_BINARY_DIR}/unwritten)
app_error_test(UnknownOptionIsOneLineNamingTheCommandAndTheOption 2
               "^airground detect: [^\n]*--bogus" detect frame.png --bogus)
app_error_test(MissingRequiredArgumentIsOneLineNamingIt 2 "^airground dataset eval: DIR is required" dataset eval)
app_error_test(MissingSubcommandIsOneLine 2 "^airground: A subcommand is required")
app_error_test(ValueOutsideTheChoicesNamesTheOption 2 "^airground detect: --detector: foo not in"
               detect frame.png --detector foo)
app_error_test(ValueThatIsNotANumberNamesTheOption 2 "^airground calib intrinsics: [^\n]*--cols"
               calib intrinsics a.png --pattern chessboard --cols x --rows 5 --square 0.01 -o ${out}/a.xml)
app_error_test(ZeroFramesNamesTheOption 2 "^airground dataset generate: --frames: Value 0 not in range 1 to"
               dataset generate --out ${out}/d --frames 0)
app_error_test(NonPositiveMarkerSizeNamesTheOption 1 "^airground dataset generate: --marker-size: must be positive"
               dataset generate --out ${out}/d --frames 1 --marker-size 0)
app_error_test(NonFiniteMarkerSizeNamesTheOption 1 "^airground dataset generate: --marker-size: must be positive"
               dataset generate --out ${out}/d --frames 1 --marker-size nan)
# `detect --debug DIR` on a file, or on a folder that cannot be created (its parent is a
# file): one line naming the option and the path, before any image is read.
app_error_test(DetectDebugOnAFileNamesTheOptionAndThePath 2
               "^airground detect: --debug: [^\n]*/CMakeLists.txt is not a folder"
               detect frame.png --debug ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
app_error_test(DetectDebugThatCannotBeCreatedNamesTheOptionAndThePath 2
               "^airground detect: --debug: cannot create [^\n]*/CMakeLists.txt/sub"
               detect frame.png --debug ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/sub)
app_error_test(DetectDebugWithAnotherDetectorNamesTheOption 2 "^airground detect: --debug: "
               detect frame.png --detector opencv --debug ${out}/debug)
# `mission --detector` (issue 17): a name outside the three, and AprilTag's detector on the
# default world's ArUco markers, each one line naming the option, before any run.
app_error_test(MissionDetectorOutsideTheChoicesNamesTheOption 2 "^airground mission: --detector: yolo not in"
               mission --detector yolo --out ${out}/m --quiet)
app_error_test(MissionAprilTagDetectorOnArUcoMarkersNamesTheOption 2
               "^airground mission: --detector: apriltag reads AprilTag families only, and the world's marker_dictionary is DICT_4X4_50"
               mission --detector apriltag --out ${out}/m --quiet)
# `bench error-budget` (issue 17): a world that turns no source on, and no seed.
app_error_test(ErrorBudgetOnAWorldWithoutSourcesNamesTheWorld 2
               "^airground bench error-budget: [^\n]*default.yaml: the world turns no error source on"
               bench error-budget --world ${PROJECT_SOURCE_DIR}/mission/worlds/default.yaml --out ${out}/eb --quiet)
app_error_test(ErrorBudgetWithoutSeedsNamesTheOption 2 "^airground bench error-budget: --seeds: Value 0 not in range"
               bench error-budget --seeds 0 --out ${out}/eb)
# `bench table1` (issue 17): the paper's Table I from the twin. The robust detector reads both
# stroked markers of the reference world and every clean one; OpenCV 4.6's defaults miss at
# least one stroked marker, and the paper's [9] (aruco2014: one threshold window) both, as in
# the paper, while it reads the three clean ones.
add_test(NAME App.TableOneRobustReadsTheStrokedMarkersTheClassicDetectorMisses
         COMMAND airground bench table1 --json)
set_tests_properties(App.TableOneRobustReadsTheStrokedMarkersTheClassicDetectorMisses PROPERTIES
  PASS_REGULAR_EXPRESSION "\"objects_in_margin\":false,\"paper\":{[^}]*},\"robust\":{\"detected\":3,\"total\":3,[^}]*},\"opencv\":{\"detected\":3,[^}]*},\"aruco2014\":{\"detected\":3,\"total\":3,[^}]*}},{\"objects_in_margin\":true,\"paper\":{\"detected\":\"5/5\",\"mean_error_mm\":78.0},\"robust\":{\"detected\":2,\"total\":2,[^}]*},\"opencv\":{\"detected\":[01],\"total\":2,[^}]*},\"aruco2014\":{\"detected\":0,\"total\":2"
  TIMEOUT 400)
app_error_test(TableOneOnAMissingWorldNamesTheFile 2 "^airground bench table1: [^\n]*no_such_world.yaml"
               bench table1 --world ${CMAKE_CURRENT_BINARY_DIR}/no_such_world.yaml)
# `bench mission --shard/--jobs` and `bench merge` (issue 14): bad arguments, one line each.
app_error_test(BenchMissionShardOutOfRangeNamesTheOption 2 "^airground bench mission: --shard 3/2: out of range"
               bench mission --shard 3/2)
app_error_test(BenchMissionShardNotKOverNNamesTheOption 2 "^airground bench mission: --shard 2: not K/N"
               bench mission --shard 2)
app_error_test(BenchMissionNoJobsNamesTheOption 2 "^airground bench mission: --jobs: Value 0 not in range"
               bench mission --jobs 0)
app_error_test(BenchMissionJobsWithProcessesNamesTheOption 2 "^airground bench mission: --jobs 2: with --processes"
               bench mission --jobs 2 --processes)
app_error_test(BenchMergeWithoutPartsNamesTheArgument 2 "^airground bench merge: parts is required" bench merge)

# `bench allocation --json`: one JSON value on stdout, Google Benchmark's timings inside it
# (it printed them as a second JSON document after its own line).
add_test(NAME App.BenchAllocationJsonIsOneValueWithTheTimings
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:airground>;bench;allocation;--instances;10;--max-size;10;--json"
                 "-DFIELDS=greedy_over_optimal_total_distance;timings" -P ${PROJECT_SOURCE_DIR}/tests/support/expect_one_json.cmake)

# `airground --version`: the project's version, then each dependency's on its own line.
add_test(NAME App.VersionNamesTheDependencies COMMAND airground --version)
set_tests_properties(App.VersionNamesTheDependencies PROPERTIES PASS_REGULAR_EXPRESSION
  "^airground ${PROJECT_VERSION}\nViSP [0-9.]+\nOpenCV [0-9.]+\nEigen [0-9.]+\nCyclone DDS [0-9.]+\nyaml-cpp [0-9.]+\n")
