add_executable(fg_vulkan_tests vulkan_mapping_test.cpp)
target_link_libraries(fg_vulkan_tests PRIVATE penumbra::fg_vulkan GTest::gtest_main)
penumbra_warnings(fg_vulkan_tests)
gtest_discover_tests(fg_vulkan_tests PROPERTIES LABELS unit)
