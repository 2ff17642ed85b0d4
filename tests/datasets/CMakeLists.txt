add_executable(test_datasets
  dataset_format_test.cpp
  detection_evaluation_test.cpp
  eval_report_test.cpp
)
target_link_libraries(test_datasets PRIVATE airground_datasets airground_datasets_cli GTest::gtest_main
                      airground_warnings)
gtest_discover_tests(test_datasets DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

# The accuracy suite (fixed-seed synthetic datasets and ViSP's AprilTag images): its own
# binary, a few minutes at most on 2 cores.
add_executable(test_datasets_accuracy accuracy_test.cpp)
target_link_libraries(test_datasets_accuracy PRIVATE airground_datasets GTest::gtest_main airground_warnings)
# One process for the whole suite, so that each dataset is rendered and evaluated once.
add_test(NAME datasets_accuracy COMMAND test_datasets_accuracy)
set_tests_properties(datasets_accuracy PROPERTIES LABELS "accuracy;long" TIMEOUT 900)
