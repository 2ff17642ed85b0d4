# Issue 16's bad inputs (the F cases) through the airground program: each ends at once with
# one line on stderr naming the file, line and field, and a non-zero exit. Small case files
# are in cases/; the big ones (F01, F02, F09) are generated here at configure time.
set(cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${generated} ${out})

# F01: 60 KB of comment between <camera> and <name> (vpXmlParserCamera crashed).
file(READ ${cases}/F17_camera_px_nan.xml camera_xml)
string(REPLACE "<px>nan</px>" "<px>256</px>" camera_xml "${camera_xml}")
string(REPEAT "c" 60000 long)
string(REPLACE "<camera>" "<camera><!--${long}-->" long_comment_xml "${camera_xml}")
file(WRITE ${generated}/F01_camera_longcomment.xml "${long_comment_xml}")
# F02: 100 000 nested '[' in OpenCV YAML (cv::FileStorage overflowed the stack).
string(REPEAT "[" 100000 brackets)
file(WRITE ${generated}/F02_deep_nested_opencv.yaml "%YAML:1.0\n---\na: ${brackets}\n")
# F09: a 1 MB robot name (the run took more than 120 s).
file(READ ${cases}/F07_world_time_limit_1e10.yaml world)
string(REPLACE "10000000000.0" "600.0" world "${world}")
string(REPEAT "n" 1000000 name)
string(REPLACE "\"name\": \"ugv0\"" "\"name\": \"${name}\"" world "${world}")
file(WRITE ${generated}/F09_world_long_name_1MB.yaml "${world}")

# F19: 200 pose pairs (ViSP's hand-eye solver took more than 120 s).
string(REPEAT "  - {ITB: {translation_m: [0, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}, CTO: {translation_m: [0, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}}\n" 200 pairs)
file(WRITE ${generated}/F19_pairs_200.yaml "format: airground-pose-pairs\nversion: 1\npairs:\n${pairs}")

function(case_test name expect_rc expect)
  app_error_test(${name} ${expect_rc} "${expect}" ${ARGN})
  set_tests_properties(App.${name} PROPERTIES LABELS reliability)
endfunction()

# World files: ranges (F05-F08), a long name (F09), duplicated keys (F21), a multi-line value (F22).
foreach(c IN ITEMS
    "F05_world_lidar_rate_1e-12|:11: field 'lidar.rate' must be in \\[0.1, 1000\\], got '1e-12'"
    "F06_world_dynamics_rate_1e12|:12: field 'mission.dynamics_rate' must be in \\[500, 10000\\]"
    "F07_world_time_limit_1e10|:12: field 'mission.time_limit' must be in \\[1, 86400\\]"
    "F08a_world_area_1e4|:4: field 'area.max\\[0\\]' must be in \\[-1000, 1000\\]"
    "F08b_world_area_1e6|:4: field 'area.max\\[0\\]' must be in \\[-1000, 1000\\]"
    "F08c_world_marker_size_1e-6|:5: field 'markers\\[0\\].size' must be in \\[0.01, 1\\]"
    "F08d_world_camera_width_2e9|:9: field 'camera.width' must be an integer in \\[16, 4096\\]"
    "F08e_world_lidar_rays_1e9|:11: field 'lidar.rays' must be an integer in \\[3, 100000\\]"
    "F21_world_duplicate_mission|:56: field 'mission' is given twice \\(first on line"
    "F21_world_duplicate_seed|:57: field 'seed' is given twice \\(first on line 7\\)"
    "F22_world_multiline_msg|:[0-9]+: ")
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 file)
  list(GET parts 1 expect)
  case_test(Mission${file} 2 "^airground mission: [^\n]*${file}.yaml${expect}"
            mission --world ${cases}/${file}.yaml --out ${out}/${file} --quiet)
endforeach()
case_test(MissionF09_world_long_name_1MB 2
          "^airground mission: [^\n]*F09_world_long_name_1MB.yaml:8: field 'ugvs\\[0\\].name' must be at most 64 characters, got 1000000\n$"
          mission --world ${generated}/F09_world_long_name_1MB.yaml --out ${out}/F09 --quiet)
case_test(MissionWorldIsADevice 2 "^airground mission: /dev/zero: is not a regular file"
          mission --world /dev/zero --out ${out}/dev --quiet)
# The output folder is checked before the run, not after it (a file is no folder).
case_test(MissionOutIsAFileIsRefusedBeforeTheRun 2
          "^airground mission: --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt: cannot create the folder"
          mission --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --quiet)
case_test(MissionNegativeSeedNamesAShortRange 2
          "^airground mission: --seed: Value -1 not in range 0 to 9223372036854775807 \\(see --help\\)\n$" mission --seed -1)

# Camera files: F01 is read (no crash: the error is the 1x1 image's), F02 deep nesting,
# F17 NaN, F24 an empty key.
case_test(DetectF01LongCommentCameraIsRead 1
          "^airground detect: [^\n]*one.png: image is 1x1 but camera file [^\n]*F01_camera_longcomment.xml is for 320x240\n$"
          detect ${cases}/one.png --camera ${generated}/F01_camera_longcomment.xml)
case_test(DetectF02DeepNestedCamera 2
          "^airground detect: [^\n]*F02_deep_nested_opencv.yaml:3: lists and maps nested deeper than 64 levels"
          detect ${cases}/one.png --camera ${generated}/F02_deep_nested_opencv.yaml)
case_test(DetectF02DeepNestedDictionary 2
          "^airground detect: [^\n]*F02_deep_nested_opencv.yaml:3: lists and maps nested deeper than 64 levels"
          detect ${cases}/one.png --dict ${generated}/F02_deep_nested_opencv.yaml)
case_test(DetectF17CameraPxNan 2
          "^airground detect: [^\n]*F17_camera_px_nan.xml:19: <px> must be a finite number, got 'nan'"
          detect ${cases}/one.png --camera ${cases}/F17_camera_px_nan.xml --marker-size 0.1)
case_test(DetectF24CameraEmptyKey 2
          "^airground detect: [^\n]*F24_camera_emptykey.yaml:7: a key in 'camera_matrix' is empty or not a name"
          detect ${cases}/one.png --camera ${cases}/F24_camera_emptykey.yaml)
case_test(DatasetGenerateF26CameraPxNan 1
          "^airground dataset generate: [^\n]*F17_camera_px_nan.xml:19: <px> must be a finite number"
          dataset generate --out ${out}/F26 --frames 2 --camera ${cases}/F17_camera_px_nan.xml)

# Pose pairs: F03 a translation of 1e300 m, F17 a NaN quaternion.
case_test(CalibExtrinsicsF03HugeTranslation 2
          "^calib extrinsics: [^\n]*F03_pairs_huge_translation.yaml:6: field 'pairs\\[0\\].ITB.translation_m\\[0\\]' must be in \\[-1000, 1000\\], got '1e300'"
          calib extrinsics --pairs ${cases}/F03_pairs_huge_translation.yaml -o ${out}/F03.yaml)
case_test(CalibExtrinsicsF19TooManyPairs 2
          "^calib extrinsics: [^\n]*F19_pairs_200.yaml:4: field 'pairs' must be a list of 0 to 80 elements, got 200\n$"
          calib extrinsics --pairs ${generated}/F19_pairs_200.yaml -o ${out}/F19.yaml)
case_test(CalibExtrinsicsF18TinyImagesAreSkippedByName 1
          "^calib extrinsics: [^\n]*F18_pairs_tiny_image.yaml: fewer pose pairs than needed: 0 given, at least 3 are needed \\(3 skipped, first p0: [^\n]*one.png: image 1x1 is smaller than 16x16 px"
          calib extrinsics --pairs ${cases}/F18_pairs_tiny_image.yaml -o ${out}/F18.yaml)
case_test(CalibExtrinsicsF17NanQuaternion 2
          "^calib extrinsics: [^\n]*F17_pairs_quaternion_nan.yaml:[0-9]+: field 'pairs\\[[0-9]+\\].[A-Z]+.quaternion_wxyz\\[0\\]' must be a finite number"
          calib extrinsics --pairs ${cases}/F17_pairs_quaternion_nan.yaml -o ${out}/F17.yaml)

# Images, datasets, live and calib intrinsics (the data side of the cases).
# Issue 16's bad inputs (reliability cases): each ends with one line naming the file, field or
# argument and a non-zero exit; no crash, no hang, nothing lost. Small case files are in
# cases/ (prefixed by area); large ones are made by the tests.
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)

find_package(ZLIB REQUIRED)
add_executable(test_reliability_data
  image_file_test.cpp
  live_input_test.cpp
)
target_link_libraries(test_reliability_data PRIVATE airground_perception airground_live ZLIB::ZLIB GTest::gtest_main airground_warnings)
target_compile_definitions(test_reliability_data PRIVATE AIRGROUND_RELIABILITY_CASES="${cases}")
gtest_discover_tests(test_reliability_data DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

# The program on one bad input: exit code, one line on stderr that matches.
function(image_error_test name expect_rc expect)
  airground_error_test(Reliability.${name} ${expect_rc} "${expect}" ${ARGN})
endfunction()
set(april_limit "the AprilTag detector takes images of 3 to 32767 pixels a side")
image_error_test(ImageTwoPixelsHighIsRefusedByTheAprilTagDetector 1 "image_F25_320x2.png: ${april_limit} \\(this one is 320x2\\)"
                 detect ${cases}/image_F25_320x2.png --detector apriltag)
image_error_test(ImageWiderThan32767IsRefusedByTheAprilTagDetector 1 "image_F25_40000x8.png: ${april_limit}"
                 detect ${cases}/image_F25_40000x8.png --detector apriltag)
image_error_test(ImageOnePixelHighFuzzIsRefusedByTheAprilTagDetector 1 "image_F25_fuzz_7x1.png: ${april_limit}"
                 detect ${cases}/image_F25_fuzz_7x1.png --detector apriltag)
image_error_test(ImageFromDevZeroIsRefusedByName 1 "^airground detect: /dev/zero: is not a regular file"
                 detect /dev/zero)
image_error_test(DataGenerateWithA30000x30000CameraIsRefusedNamingTheField 1
                 "data_camera_30000x30000.yaml: field image_width x image_height: image of 30000x30000 pixels, more than the limit"
                 dataset generate --out ${work}/unwritten_dataset --frames 1 --no-progress --camera ${cases}/data_camera_30000x30000.yaml)
image_error_test(LiveVideoWithoutMoovAtomIsOneLineWithoutFfmpegsOwn 1
                 "^airground live: source '[^']*live_moov_missing.mp4': not a video file FFmpeg can decode\n$"
                 live --source ${cases}/live_moov_missing.mp4 --stats-period 0)
image_error_test(LiveOpenCvThreadsOutsideItsRangeIsRefused 1
                 "^airground live: argument --opencv-threads: must be from 1 to 256 \\(got 100000\\)"
                 live --source ${cases} --max-frames 3 --opencv-threads 100000)
image_error_test(LiveRecordWithoutMarkerSizeIsRefused 1 "^airground live: argument --record: needs --marker-size"
                 live --source ${cases} --record ${work}/unwritten_recording)

# Dataset cases: one 5-frame dataset made once (a fixture), copied and broken by each test.
set(case_script ${CMAKE_CURRENT_SOURCE_DIR}/data_case.cmake)
function(data_case_test name)
  add_test(NAME Reliability.${name}
           COMMAND ${CMAKE_COMMAND} "-DA=$<TARGET_FILE:airground>" -DBASE=${work}/data_base -DWORK=${work}
                   -DCASES=${cases} -DCASE=${name} "-DONE_LINE_SCRIPT=${AIRGROUND_EXPECT_ERROR}" -P ${case_script})
  set_tests_properties(Reliability.${name} PROPERTIES FIXTURES_REQUIRED reliability_data_base)
endfunction()
add_test(NAME Reliability.DataBaseDataset
         COMMAND ${CMAKE_COMMAND} "-DA=$<TARGET_FILE:airground>" -DBASE=${work}/data_base -DCASE=setup -P ${case_script})
set_tests_properties(Reliability.DataBaseDataset PROPERTIES FIXTURES_SETUP reliability_data_base)
foreach(name IN ITEMS DataTruthCutToTwoLines DataTruthIsAFolder DataTruthIsDevZero DataImageAbsolutePath
                      DataImageDotDotPath DataMarkerIdTooLarge DataBlackImagesReport DataGenerateKilled
                      DataFolderWithoutDatasetYaml DataEvalSkipsAnImageTheAprilTagDetectorCannotTake
                      DataEvalOutThatCannotBeMadeIsRefusedFirst
                      LiveRecordStoppedByABadFrameKeepsTheFramesBefore
                      LivePublishToAClosedPortCountsEveryLine)
  data_case_test(${name})
endforeach()
set_tests_properties(Reliability.DataGenerateKilled Reliability.LivePublishToAClosedPortCountsEveryLine
                     PROPERTIES TIMEOUT 120)

# calib intrinsics on OpenCV's sample chessboard photos (opencv-doc): left.jpg, 612x459 and
# without a board, first in name order, must not decide the image size of left01-14.
set(opencv_samples /usr/share/doc/opencv-doc/examples/data)
if(EXISTS ${opencv_samples}/left01.jpg)
  data_case_test(CalibOddFirstImageIsSkipped)
  set_tests_properties(Reliability.CalibOddFirstImageIsSkipped PROPERTIES TIMEOUT 300)
endif()
