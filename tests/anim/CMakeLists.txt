add_executable(anim_tests
  clip_test.cpp
  hierarchy_test.cpp
  sampler_test.cpp
  skinning_test.cpp
  animation_systems_test.cpp)
target_link_libraries(anim_tests PRIVATE penumbra::anim penumbra::scene penumbra_test_support GTest::gtest_main)
# The systems test loads SimpleSkin from the shared samples, read in place.
target_compile_definitions(anim_tests PRIVATE PENUMBRA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                             PENUMBRA_CONTENT_DIR="${PROJECT_SOURCE_DIR}/content")
penumbra_warnings(anim_tests)
gtest_discover_tests(anim_tests PROPERTIES LABELS unit)
