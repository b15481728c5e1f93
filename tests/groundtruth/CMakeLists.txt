add_executable(groundtruth_tests
  analytic_test.cpp
  determinism_test.cpp
  cache_test.cpp)
target_link_libraries(groundtruth_tests PRIVATE penumbra::groundtruth penumbra_test_support GTest::gtest_main)
penumbra_warnings(groundtruth_tests)
gtest_discover_tests(groundtruth_tests PROPERTIES LABELS unit)
