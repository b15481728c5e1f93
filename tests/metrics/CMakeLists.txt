add_executable(metrics_tests
  error_stats_test.cpp
  pfm_test.cpp
  png_test.cpp)
target_link_libraries(metrics_tests PRIVATE penumbra::metrics penumbra_test_support GTest::gtest_main)
penumbra_warnings(metrics_tests)
gtest_discover_tests(metrics_tests PROPERTIES LABELS unit)
