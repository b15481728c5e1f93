add_executable(ecs_tests
  command_buffer_test.cpp
  entity_test.cpp
  schedule_parallel_test.cpp
  schedule_shuffle_test.cpp
  schedule_test.cpp
  storage_test.cpp
  view_test.cpp)
target_link_libraries(ecs_tests PRIVATE penumbra::ecs penumbra_test_support GTest::gtest_main)
penumbra_warnings(ecs_tests)
gtest_discover_tests(ecs_tests PROPERTIES LABELS unit)
