# Frame-graph unit tests against the null backend; no Vulkan. Golden plan
# dumps live in golden/; PENUMBRA_UPDATE_GOLDEN=1 ./fg_tests rewrites them
# and fails (review the diff, then run again without it).
add_executable(fg_tests
  fg_test_util.cpp
  barriers_test.cpp
  culling_test.cpp
  execution_test.cpp
  golden_test.cpp
  ordering_test.cpp
  aliasing_test.cpp
  persistent_test.cpp
  pool_test.cpp
  trace_test.cpp
  versioning_test.cpp)
target_link_libraries(fg_tests PRIVATE penumbra::fg penumbra_test_support GTest::gtest_main)
target_compile_definitions(fg_tests PRIVATE PENUMBRA_FG_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
penumbra_warnings(fg_tests)
gtest_discover_tests(fg_tests PROPERTIES LABELS unit)
