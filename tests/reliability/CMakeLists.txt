# Issue 16's bad inputs (reliability cases): each ends with one line naming the file, field or
# argument and a non-zero exit; no crash, no hang, nothing lost. Small case files are in
# cases/ (prefixed by area); large ones are made by the tests.
set(cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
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
  set(cmd "$<TARGET_FILE:airground>")
  foreach(arg IN LISTS ARGN)
    string(APPEND cmd ";${arg}")
  endforeach()
  add_test(NAME Reliability.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DEXPECT_RC=${expect_rc}" "-DEXPECT=${expect}" -DONE_LINE=ON
                   -P ${AIRGROUND_EXPECT_ERROR})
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
