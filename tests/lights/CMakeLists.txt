add_executable(lights_tests
  area_light_test.cpp
  light_view_test.cpp
  poisson_disk_test.cpp)
target_link_libraries(lights_tests PRIVATE penumbra::lights penumbra_test_support GTest::gtest_main)
penumbra_warnings(lights_tests)
gtest_discover_tests(lights_tests PROPERTIES LABELS unit)
