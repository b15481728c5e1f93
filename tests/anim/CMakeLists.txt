add_executable(anim_tests
  clip_test.cpp
  hierarchy_test.cpp
  sampler_test.cpp
  skinning_test.cpp)
target_link_libraries(anim_tests PRIVATE penumbra::anim penumbra_test_support GTest::gtest_main)
penumbra_warnings(anim_tests)
gtest_discover_tests(anim_tests PROPERTIES LABELS unit)
