add_executable(core_tests result_test.cpp)
target_link_libraries(core_tests PRIVATE penumbra::core GTest::gtest_main)
penumbra_warnings(core_tests)
gtest_discover_tests(core_tests PROPERTIES LABELS unit)
